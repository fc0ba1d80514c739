#include "trial_journal.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "law_trial_codec.hpp"

namespace fieldguide::detail {

namespace {
constexpr const char* kFormat = "fieldguide-law-evaluation-journal";
}

TrialJournal::TrialJournal(std::string path, std::string problem, std::string fingerprint,
                           int trials)
    : path_(std::move(path)),
      problem_(std::move(problem)),
      fingerprint_(std::move(fingerprint)),
      trials_(trials) {}

std::string TrialJournal::header() const {
  return nlohmann::json{{"format", kFormat},
                        {"version", 1},
                        {"problem", problem_},
                        {"trials", trials_},
                        {"fingerprint", fingerprint_}}
      .dump();
}

void TrialJournal::check_header(const std::string& line) const {
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception&) {
    throw Error(path_ + ":1: not a Monte Carlo journal", "give another journal file");
  }
  const auto text = [&h](const char* key) {
    const auto it = h.find(key);
    return it != h.end() && it->is_string() ? it->get<std::string>() : std::string("?");
  };
  const auto it = h.is_object() ? h.find("trials") : h.end();
  const int trials = it != h.end() && it->is_number_integer() ? it->get<int>() : -1;
  if (!h.is_object() || text("format") != kFormat)
    throw Error(path_ + ":1: not a Monte Carlo journal", "give another journal file");
  if (text("problem") != problem_ || trials != trials_ || text("fingerprint") != fingerprint_)
    throw Error(path_ + ": the journal is of another evaluation (problem '" + text("problem") +
                    "', " + std::to_string(trials) + " trials, fingerprint " + text("fingerprint") +
                    "; this one: '" + problem_ + "', " + std::to_string(trials_) + " trials, " +
                    fingerprint_ + ")",
                "the law, the starts, the flight options or the re-solve settings differ: "
                "give a new journal file, or remove this one to start over");
}

std::vector<std::optional<LawTrial>> TrialJournal::resume() const {
  std::vector<std::optional<LawTrial>> done(trials_);
  if (path_.empty()) return done;
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec))
    throw Error("the journal '" + path_ + "' is a directory", "give a file name");
  if (!std::filesystem::exists(path_, ec) || std::filesystem::file_size(path_, ec) == 0) {
    write_file_atomic(path_, header() + "\n");
    return done;
  }
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw Error("cannot read the journal '" + path_ + "'");
  std::string line, kept = header() + "\n";
  std::getline(in, line);
  check_header(line);
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      if (in.peek() == EOF) break;  // the half-written last line of a killed run
      throw Error(path_ + ":" + std::to_string(lineno) + ": not a JSON line",
                  "the journal is damaged; remove this line to resume from the rest");
    }
    try {
      const int i = json_integer(j, "trial", 0, trials_ - 1);
      if (done[i]) throw Error("trial " + std::to_string(i) + " is recorded twice");
      done[i] = law_trial_from_record(j.at("record"));
    } catch (const std::exception& e) {
      throw Error(path_ + ":" + std::to_string(lineno) + ": " + e.what(),
                  "the journal is damaged; remove this line to resume from the rest");
    }
    kept += line + "\n";
  }
  write_file_atomic(path_, kept);  // without a torn last line, which appending would extend
  return done;
}

void TrialJournal::append(int index, const LawTrial& trial) const {
  if (path_.empty()) return;
  // Invalid UTF-8 in a solver's message must not end the run here.
  append_line(path_, nlohmann::json{{"trial", index}, {"record", law_trial_record(trial)}}.dump(
                         -1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace fieldguide::detail
