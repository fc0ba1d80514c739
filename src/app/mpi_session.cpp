#include "mpi_session.hpp"

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "fieldguide/core/error.hpp"

#ifdef FIELDGUIDE_HAVE_MPI
#include <dlfcn.h>
#include <mpi.h>
#endif

namespace fieldguide::app {
namespace {

int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : 0;
}

#ifdef FIELDGUIDE_HAVE_MPI
// Tags of the messages between rank 0 and a worker.
constexpr int kTaskTag = 1;     // rank 0 → worker: one int, the task
constexpr int kReleaseTag = 2;  // rank 0 → worker: no more tasks
constexpr int kResultTag = 3;   // worker → rank 0: int task, then the payload's bytes

void check(int code, const char* what) {
  if (code != MPI_SUCCESS)
    throw Error(std::string("MPI: ") + what + " failed (code " + std::to_string(code) + ")",
                "check the launcher's setup (mpirun --hostfile, the network between nodes)");
}

// Debian's sequential MUMPS, which IPOPT loads, defines dummy MPI_Init,
// MPI_Finalize and MPI_Comm_rank of its own, and the dynamic linker finds
// them first. IPOPT must keep them (a real MPI_Init in every serial solve
// would be wrong), so ours are taken from the MPI library itself: the one
// that defines MPI_Comm_size, which MUMPS does not.
template <typename Function>
Function real_mpi(const char* name) {
  Dl_info info;
  if (!dladdr(reinterpret_cast<void*>(&MPI_Comm_size), &info) || !info.dli_fname)
    throw Error("MPI: cannot find the MPI library in this process");
  void* library = ::dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD);
  void* symbol = library ? ::dlsym(library, name) : nullptr;
  if (!symbol) throw Error(std::string("MPI: ") + name + " not found in " + info.dli_fname);
  return reinterpret_cast<Function>(symbol);
}

int init_mpi() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized)
    check(real_mpi<int (*)(int*, char***)>("MPI_Init")(nullptr, nullptr), "MPI_Init");
  int rank = 0;
  check(real_mpi<int (*)(MPI_Comm, int*)>("MPI_Comm_rank")(MPI_COMM_WORLD, &rank), "MPI_Comm_rank");
  return rank;
}

// Waits for a message without spinning: MPI_Probe busy-polls, and a
// coordinator that waits most of the time would take a core from the
// workers. A pause of 0.2 ms is nothing beside an extremal's solve.
void wait_for(int source, int tag, MPI_Status& status) {
  for (int arrived = 0;;) {
    check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &arrived, &status), "waiting for a message");
    if (arrived) return;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

class MpiWorkers final : public RemoteWorkers {
 public:
  explicit MpiWorkers(int size) : size_(size) {}
  int size() const override { return size_ - 1; }
  void assign(int worker, int task) override {
    check(MPI_Send(&task, 1, MPI_INT, worker + 1, kTaskTag, MPI_COMM_WORLD), "sending a task");
  }
  void release(int worker) override {
    check(MPI_Send(nullptr, 0, MPI_INT, worker + 1, kReleaseTag, MPI_COMM_WORLD),
          "releasing a worker");
  }
  Result receive() override {
    MPI_Status status;
    wait_for(MPI_ANY_SOURCE, kResultTag, status);
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    std::string message(static_cast<std::size_t>(bytes), '\0');
    check(MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE),
          "receiving a result");
    // "TASK\tPAYLOAD", as the worker processes of one machine send theirs.
    const std::size_t tab = message.find('\t');
    if (tab == std::string::npos) throw Error("MPI: a result without its task");
    return {status.MPI_SOURCE - 1, std::stoi(message.substr(0, tab)), message.substr(tab + 1)};
  }

 private:
  int size_;
};

class MpiTasks final : public TaskSource {
 public:
  std::optional<int> next() override {
    MPI_Status status;
    wait_for(0, MPI_ANY_TAG, status);
    int task = -1;
    const int count = status.MPI_TAG == kTaskTag ? 1 : 0;
    check(MPI_Recv(&task, count, MPI_INT, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "receiving a task");
    if (status.MPI_TAG == kReleaseTag) return std::nullopt;
    return task;
  }
  void reply(int task, const std::string& payload) override {
    std::string message = std::to_string(task) + "\t" + payload;
    check(MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kResultTag,
                   MPI_COMM_WORLD),
          "sending a result");
  }
};
#endif

}  // namespace

bool launched_with_several_ranks() {
  return env_int("OMPI_COMM_WORLD_SIZE") > 1 || env_int("PMI_SIZE") > 1 ||
         (env_int("SLURM_NTASKS") > 1 && std::getenv("PMI_RANK") != nullptr);
}

std::unique_ptr<MpiSession> MpiSession::start_if_launched() {
  if (!launched_with_several_ranks()) return nullptr;
#ifdef FIELDGUIDE_HAVE_MPI
  const int rank = init_mpi();
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return std::unique_ptr<MpiSession>(new MpiSession(rank, size));
#else
  throw Error(
      "this fieldguide was built without MPI, but a launcher started it as one of several "
      "ranks (every rank would run the whole command)",
      "rebuild with Debian's libopenmpi-dev installed, or run it without mpirun");
#endif
}

MpiSession::MpiSession(int rank, int size) : rank_(rank), size_(size) {
#ifdef FIELDGUIDE_HAVE_MPI
  if (rank == 0)
    workers_ = std::make_unique<MpiWorkers>(size);
  else
    tasks_ = std::make_unique<MpiTasks>();
#endif
}

MpiSession::~MpiSession() {
#ifdef FIELDGUIDE_HAVE_MPI
  real_mpi<int (*)()>("MPI_Finalize")();
#endif
}

void MpiSession::abort_job() {
#ifdef FIELDGUIDE_HAVE_MPI
  MPI_Abort(MPI_COMM_WORLD, 1);
#endif
  std::abort();  // not reached under MPI
}

RemoteWorkers& MpiSession::workers() {
  if (!workers_) throw Error("MPI: only rank 0 has workers");
  return *workers_;
}

TaskSource& MpiSession::tasks() {
  if (!tasks_) throw Error("MPI: rank 0 takes no tasks");
  return *tasks_;
}

}  // namespace fieldguide::app
