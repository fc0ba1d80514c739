#include "config.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "fieldguide/core/error.hpp"
#include "toml_document.hpp"

namespace fieldguide::app {

namespace {

std::string normalized(std::string key) {
  std::replace(key.begin(), key.end(), '_', '-');
  return key;
}

CLI::Option* find_option(CLI::App& cmd, const std::string& key) {
  if (CLI::Option* o = cmd.get_option_no_throw("--" + key)) return o;
  if (CLI::Option* o = cmd.get_option_no_throw(key); o && o->get_lnames().empty()) return o;
  return nullptr;  // positional arguments are found by their name
}

std::string known_keys(CLI::App& cmd) {
  std::string s;
  for (const CLI::Option* o : cmd.get_options()) {
    std::string name = o->get_lnames().empty() ? o->get_name() : o->get_lnames().front();
    if (name == "help" || name == "config" || name.empty()) continue;
    s += (s.empty() ? "" : ", ") + name;
  }
  return s;
}

enum class Kind { Flag, Integer, Number, Text };

Kind expected_kind(const CLI::Option& o) {
  if (o.get_expected_max() == 0) return Kind::Flag;
  const std::string t = o.get_type_name();
  if (t.rfind("INT", 0) == 0 || t.rfind("UINT", 0) == 0) return Kind::Integer;
  if (t.rfind("FLOAT", 0) == 0) return Kind::Number;
  return Kind::Text;
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Flag: return "true or false";
    case Kind::Integer: return "an integer";
    case Kind::Number: return "a number";
    case Kind::Text: return "a string";
  }
  return "";
}

// One scalar as the option's text, or an error message.
std::string scalar_text(const toml::node& n, Kind kind, bool& ok) {
  ok = true;
  if (kind == Kind::Flag) {
    if (auto b = n.value_exact<bool>()) return *b ? "true" : "false";
  } else if (kind == Kind::Integer) {
    if (auto i = n.value_exact<int64_t>()) return std::to_string(*i);
  } else if (kind == Kind::Number) {
    if (auto i = n.value_exact<int64_t>()) return std::to_string(*i);
    if (auto d = n.value_exact<double>()) {
      char b[40];
      std::snprintf(b, sizeof b, "%.17g", *d);
      return b;
    }
  } else {
    if (auto s = n.value_exact<std::string>()) return *s;
  }
  ok = false;
  return {};
}

struct Pending {
  CLI::Option* option;
  std::vector<std::string> values;
  std::string key, at;
};

// Checks the entries of one table against `cmd`; collects what to apply.
void check_table(CLI::App& cmd, const toml::table& table, const TomlDocument& doc,
                 std::vector<Pending>* pending, bool skip_tables = false) {
  for (const auto& [k, node] : table) {
    const std::string key = normalized(doc.key_text(k));
    if (skip_tables && node.is_table() && key != "variant") continue;  // a command's table
    const std::string at = doc.where(k.source());
    if (key == "config")
      throw Error(at + ": key 'config': a config file cannot name another config file");
    // variant = { KEY = "VALUE" } for --variant KEY=VALUE
    if (key == "variant" && node.is_table()) {
      CLI::Option* o = find_option(cmd, "variant");
      if (!o) throw Error(at + ": unknown key 'variant' for 'fieldguide " + cmd.get_name() + "'");
      Pending p{o, {}, key, at};
      for (const auto& [vk, vn] : *node.as_table()) {
        std::string text;
        if (auto s = vn.value_exact<std::string>())
          text = *s;
        else if (auto d = vn.value<double>())
          text = std::to_string(*d);
        else if (auto b = vn.value_exact<bool>())
          text = *b ? "true" : "false";
        else
          throw Error(doc.where(vk.source()) + ": key 'variant." + doc.key_text(vk) +
                      "' must be a string, number or boolean");
        p.values.push_back(doc.key_text(vk) + "=" + text);
      }
      if (pending) pending->push_back(p);
      continue;
    }
    CLI::Option* o = find_option(cmd, key);
    if (!o)
      throw Error(at + ": unknown key '" + key + "' for 'fieldguide " + cmd.get_name() + "'",
                  "known keys: " + known_keys(cmd));
    const Kind kind = expected_kind(*o);
    const bool many = o->get_items_expected_max() > 1;
    Pending p{o, {}, key, at};
    auto add = [&](const toml::node& n) {
      bool ok = false;
      std::string text = scalar_text(n, kind, ok);
      if (!ok)
        throw Error(doc.where(n.source()) + ": key '" + key + "' must be " + kind_name(kind) +
                    (many ? " (or an array of them)" : "") + "; the file gives " +
                    std::string(toml::impl::node_type_friendly_names[static_cast<int>(n.type())]));
      p.values.push_back(std::move(text));
    };
    if (const toml::array* arr = node.as_array()) {
      if (!many) throw Error(at + ": key '" + key + "' takes one value, not an array");
      for (const toml::node& n : *arr) add(n);
    } else if (node.is_table()) {
      throw Error(at + ": key '" + key + "' takes a value, not a table");
    } else {
      add(node);
    }
    if (pending) pending->push_back(std::move(p));
  }
}

}  // namespace

void add_config_option(CLI::App& command, std::string& path) {
  command.add_option("--config", path,
                     "TOML run config: keys are this command's long options (e.g. swarm = 40,\n"
                     "method = \"pso+gpm\"), 'id' for the problem; a [COMMAND] table holds\n"
                     "another command's keys. The command line wins over the file (docs/cli.md).");
}

void apply_config(CLI::App& cmd, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the config '" + path + "'", "check the path");
  std::ostringstream text;
  text << in.rdbuf();
  apply_config_text(cmd, text.str(), path);
}

void apply_config_text(CLI::App& cmd, const std::string& text, const std::string& path) {
  const TomlDocument doc(text, path);
  const toml::table& root = doc.root();
  CLI::App* parent = cmd.get_parent();
  std::vector<Pending> pending;
  for (const auto& [k, node] : root) {
    const std::string key = normalized(doc.key_text(k));
    if (!node.is_table() || key == "variant") continue;
    CLI::App* other = nullptr;
    if (parent)
      for (CLI::App* s : parent->get_subcommands([](CLI::App*) { return true; }))
        if (s->get_name() == key) other = s;
    if (!other)
      throw Error(doc.where(k.source()) + ": unknown table [" + key + "]",
                  "tables are named after commands: solve, field, fit-law, guide, reproduce");
    // Another command's keys are checked now, so a typo fails early.
    check_table(*other, *node.as_table(), doc, other == &cmd ? &pending : nullptr);
  }
  check_table(cmd, root, doc, &pending, true);
  for (Pending& p : pending) {
    if (p.option->count() > 0) continue;  // given on the command line
    try {
      p.option->clear();
      for (const auto& v : p.values) p.option->add_result(v);
      p.option->run_callback();
    } catch (const CLI::ParseError& e) {
      throw Error(p.at + ": key '" + p.key + "': " + e.what());
    }
  }
}

}  // namespace fieldguide::app
