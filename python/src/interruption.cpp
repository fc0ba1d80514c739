#include "interruption.hpp"

namespace fieldguide::python {

bool Interruption::poll() const {
  if (tripped_->load()) return true;
  py::gil_scoped_acquire acquired;
  if (PyErr_CheckSignals() != 0) {
    // The handler's exception is replaced by ours (raise_if_tripped), which
    // says which call was stopped.
    PyErr_Clear();
    tripped_->store(true);
  }
  return tripped_->load();
}

void Interruption::raise_if_tripped() const {
  if (!tripped_->load()) return;
  PyErr_SetString(PyExc_KeyboardInterrupt, (call_ + " stopped by Ctrl-C").c_str());
  throw py::error_already_set();
}

}  // namespace fieldguide::python
