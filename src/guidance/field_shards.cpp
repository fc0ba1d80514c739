// Joining the slices of a field solved as a job array (FieldOptions::shard).
#include <fstream>
#include <nlohmann/json.hpp>

#include "fieldguide/core/error.hpp"
#include "fieldguide/core/io.hpp"
#include "fieldguide/guidance/extremal_field.hpp"

namespace fieldguide {
namespace {

struct Slice {
  std::string path;
  nlohmann::json header;  // without its "shard" entry
  int shard = 0, shards = 1;
  std::vector<std::string> lines;  // the extremal lines, as written
};

Slice read_slice(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the field slice '" + path + "'");
  Slice s;
  s.path = path;
  std::string line;
  std::getline(in, line);
  try {
    s.header = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception&) {
    throw Error(path + ":1: not a field file header");
  }
  const auto slice = s.header.find("shard");
  if (slice == s.header.end() || !slice->is_array() || slice->size() != 2)
    throw Error(path + ": not a slice of a field (its header has no \"shard\")",
                "make slices with FieldOptions::shard and FieldOptions::shards");
  s.shard = (*slice)[0].get<int>();
  s.shards = (*slice)[1].get<int>();
  s.header.erase("shard");
  while (std::getline(in, line))
    if (!line.empty()) s.lines.push_back(line);
  // A torn last line (a killed slice) is not a finished extremal.
  if (!s.lines.empty() && !nlohmann::json::accept(s.lines.back())) s.lines.pop_back();
  return s;
}

// Every slice of the same field, each once.
void check_slices(const std::vector<Slice>& slices) {
  if (slices.empty()) throw Error("merge: no field slices given");
  const int n = slices.front().shards;
  std::vector<const Slice*> by_shard(n, nullptr);
  for (const Slice& s : slices) {
    if (s.header != slices.front().header || s.shards != n)
      throw Error("merge: '" + s.path + "' is a slice of another field than '" +
                      slices.front().path + "' (problem, settings or slice count differ)",
                  "give the slices of one field, made with the same options");
    if (s.shard < 0 || s.shard >= n)
      throw Error("merge: '" + s.path + "' names a slice outside 0.." + std::to_string(n - 1));
    if (by_shard[s.shard])
      throw Error("merge: slice " + std::to_string(s.shard) + " is given twice ('" +
                  by_shard[s.shard]->path + "' and '" + s.path + "')");
    by_shard[s.shard] = &s;
  }
  for (int k = 0; k < n; ++k)
    if (!by_shard[k])
      throw Error("merge: slice " + std::to_string(k) + " of " + std::to_string(n) + " is missing",
                  "generate it with FieldOptions::shard = " + std::to_string(k) +
                      " of FieldOptions::shards = " + std::to_string(n));
}

}  // namespace

ExtremalField merge_field_shards(const std::vector<std::string>& paths, const std::string& out) {
  std::vector<Slice> slices;
  for (const std::string& p : paths) slices.push_back(read_slice(p));
  check_slices(slices);
  const int n = slices.front().header.at("extremals").get<int>();
  std::vector<const std::string*> line_of(n, nullptr);
  for (const Slice& s : slices)
    for (const std::string& line : s.lines) {
      const int i = nlohmann::json::parse(line).at("index").get<int>();
      if (i < 0 || i >= n || i % s.shards != s.shard)
        throw Error("merge: '" + s.path + "' holds extremal " + std::to_string(i) +
                    ", which is not in its slice");
      if (line_of[i]) throw Error("merge: extremal " + std::to_string(i) + " appears twice");
      line_of[i] = &line;
    }
  std::string missing;
  for (int i = 0; i < n; ++i)
    if (!line_of[i]) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw Error("merge: extremals " + missing + " are missing (an unfinished slice)",
                "rerun the slice that holds them with the same command: it resumes");
  std::string text = slices.front().header.dump() + "\n";
  for (const std::string* line : line_of) text += *line + "\n";
  ExtremalField merged = parse_field(text, out);  // validated before anything is written
  write_file_atomic(out, text);
  return merged;
}

}  // namespace fieldguide
