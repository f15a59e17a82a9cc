#include "dancepro/io/config.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <limits>
#include <map>
#include <type_traits>
#include <sstream>

#include "dancepro/io/error.hpp"

namespace dancepro::io {
namespace {

// Where a value came from, for error messages: "FILE:LINE" or "key=value".
struct Origin {
  std::string file;
  long line = 0;
};

[[noreturn]] void fail(const Origin& at, const std::string& message) {
  throw Error(at.file, at.line, message);
}

Origin origin_of(const std::string& file, const YAML::Node& node) {
  return {file, node.Mark().line >= 0 ? node.Mark().line + 1 : 0};
}

// Whether `text` is a decimal integer literal (so that a failed conversion means its magnitude).
bool is_integer_literal(const std::string& text) {
  std::size_t at = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  if (at == text.size()) return false;
  for (; at < text.size(); ++at)
    if (text[at] < '0' || text[at] > '9') return false;
  return true;
}

template <class T>
T scalar_as(const YAML::Node& node, const std::string& path, const char* expected,
            const Origin& at) {
  // An integer field says which integers it holds: 10^12 is an integer, just not an `int`.
  std::string wanted = expected;
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>)
    wanted += " from " + std::to_string(std::numeric_limits<T>::min()) + " to " +
              std::to_string(std::numeric_limits<T>::max());
  if (!node.IsScalar()) fail(at, path + ": expected " + wanted);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      if (is_integer_literal(node.Scalar()))
        fail(at, path + ": " + node.Scalar() + " is out of range (expected " + wanted + ")");
    }
    fail(at, path + ": expected " + wanted + ", got '" + node.Scalar() + "'");
  }
}

template <class T>
std::vector<T> sequence_as(const YAML::Node& node, const std::string& path, const char* expected,
                           const Origin& at) {
  if (!node.IsSequence()) fail(at, path + ": expected a list of " + std::string(expected));
  std::vector<T> out;
  for (const auto& item : node) out.push_back(scalar_as<T>(item, path, expected, at));
  return out;
}

void assign(const ConfigField& field, const YAML::Node& node, const Origin& at) {
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, bool>) *target = scalar_as<bool>(node, field.path, "true or false", at);
        else if constexpr (std::is_same_v<T, int>) *target = scalar_as<int>(node, field.path, "an integer", at);
        else if constexpr (std::is_same_v<T, std::int64_t>) *target = scalar_as<std::int64_t>(node, field.path, "an integer", at);
        else if constexpr (std::is_same_v<T, double>) *target = scalar_as<double>(node, field.path, "a number", at);
        else if constexpr (std::is_same_v<T, std::string>) *target = scalar_as<std::string>(node, field.path, "a string", at);
        else if constexpr (std::is_same_v<T, std::vector<int>>) *target = sequence_as<int>(node, field.path, "integers", at);
        else if constexpr (std::is_same_v<T, std::vector<double>>) *target = sequence_as<double>(node, field.path, "numbers", at);
        else *target = sequence_as<std::string>(node, field.path, "strings", at);
      },
      field.target);
  if (const auto* text = std::get_if<std::string*>(&field.target); text && !field.choices.empty()) {
    bool allowed = false;
    std::string list;
    for (const auto& c : field.choices) {
      allowed = allowed || c == **text;
      list += (list.empty() ? "" : "|") + c;
    }
    if (!allowed) fail(at, field.path + ": '" + **text + "' is not one of " + list);
  }
}

const ConfigField* find_field(const ConfigSchema& schema, const std::string& path) {
  for (const auto& f : schema)
    if (f.path == path) return &f;
  return nullptr;
}

bool is_prefix_of_field(const ConfigSchema& schema, const std::string& path) {
  for (const auto& f : schema)
    if (f.path.size() > path.size() && f.path.compare(0, path.size(), path) == 0 &&
        f.path[path.size()] == '.')
      return true;
  return false;
}

void load_map(const ConfigSchema& schema, const YAML::Node& map, const std::string& prefix,
              const std::string& file) {
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    const Origin at = origin_of(file, entry.first);
    if (const auto* field = find_field(schema, path)) {
      assign(*field, entry.second, origin_of(file, entry.second));
    } else if (is_prefix_of_field(schema, path)) {
      if (!entry.second.IsMap()) fail(at, path + ": expected a section of keys");
      load_map(schema, entry.second, path, file);
    } else {
      fail(at, "unknown key '" + path + "'");
    }
  }
}

std::string value_text(const ConfigField& field) {
  YAML::Emitter out;
  out << YAML::Flow;
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, double>) {
          std::ostringstream number;
          number.precision(17);
          number << *target;
          std::string s = number.str();
          // keep it a float to a YAML reader: "1" -> "1.0"
          if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
          out << s;
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          out << YAML::BeginSeq;
          for (double v : *target) out << v;
          out << YAML::EndSeq;
        } else {
          out << *target;
        }
      },
      field.target);
  return out.c_str();
}

// "a.b=value" overrides from a YAML map, scalars and lists emitted back as YAML.
void flatten(const YAML::Node& node, const std::string& path, std::vector<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      flatten(entry.second, path.empty() ? key : path + "." + key, out);
    }
    return;
  }
  YAML::Emitter value;
  value << YAML::Flow << node;
  out.push_back(path + "=" + value.c_str());
}

}  // namespace

void load_config(const ConfigSchema& schema, const std::filesystem::path& file,
                 std::span<const std::string> overrides) {
  if (!file.empty()) {
    const std::string name = file.string();
    std::ifstream in(file);
    if (!in) throw Error(name, "cannot open config file");
    YAML::Node root;
    try {
      root = YAML::Load(in);
    } catch (const YAML::ParserException& e) {
      throw Error(name, e.mark.line + 1, "invalid YAML: " + e.msg);
    }
    if (root.IsDefined() && !root.IsNull()) {
      if (!root.IsMap()) throw Error(name, "a config must be a map of keys");
      load_map(schema, root, "", name);
    }
  }
  for (const auto& text : overrides) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error(text, "an override must be key=value");
    const std::string path = text.substr(0, eq);
    const auto* field = find_field(schema, path);
    if (!field) throw Error(text, "unknown key '" + path + "'");
    YAML::Node node;
    try {
      node = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      throw Error(text, "invalid value: " + e.msg);
    }
    assign(*field, node, Origin{text, 0});
  }
}

std::string dump_config(const ConfigSchema& schema, bool with_comments) {
  // Emit in schema order, opening and closing sections as the dotted prefixes change.
  std::ostringstream out;
  std::vector<std::string> open;  // currently open sections
  for (const auto& field : schema) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream split(field.path);
    while (std::getline(split, part, '.')) parts.push_back(part);
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common])
      ++common;
    open.resize(common);
    for (std::size_t k = common; k + 1 < parts.size(); ++k) {
      out << std::string(2 * k, ' ') << parts[k] << ":\n";
      open.push_back(parts[k]);
    }
    const std::string indent(2 * (parts.size() - 1), ' ');
    if (with_comments && !field.help.empty()) {
      out << indent << "# " << field.help;
      if (!field.choices.empty()) {
        out << " (";
        for (std::size_t c = 0; c < field.choices.size(); ++c)
          out << (c ? "|" : "") << field.choices[c];
        out << ")";
      }
      out << "\n";
    }
    out << indent << parts.back() << ": " << value_text(field) << "\n";
  }
  return out.str();
}

void apply_config_text(const ConfigSchema& schema, const std::string& yaml,
                       const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw Error(origin, "invalid YAML config: " + e.msg);
  }
  if (!root.IsMap()) throw Error(origin, "the stored config is not a map of keys");
  std::vector<std::string> overrides;
  flatten(root, "", overrides);
  try {
    load_config(schema, {}, overrides);
  } catch (const Error& e) {
    throw Error(origin, "stored config: " + e.file() + ": " + e.message());
  }
}

}  // namespace dancepro::io
