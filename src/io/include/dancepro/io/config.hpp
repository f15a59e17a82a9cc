// YAML configs with `key=value` overrides, described once by a schema.
//
// A tool's config is a plain struct; its schema lists each field's dotted path, a pointer to the
// member and a one-line comment. From that one table come: reading a YAML file (an unknown key
// is an error that names its path), command-line overrides (`train.lr=3e-4`, also for keys the
// file leaves out), the commented reference config (`--dump-config`), and the resolved config
// that a run directory or a model file stores.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace dancepro::io {

struct ConfigField {
  using Target = std::variant<bool*, int*, std::int64_t*, double*, std::string*,
                              std::vector<int>*, std::vector<double>*, std::vector<std::string>*>;
  ConfigField(std::string path_, Target target_, std::string help_,
              std::vector<std::string> choices_ = {})
      : path(std::move(path_)), target(target_), help(std::move(help_)),
        choices(std::move(choices_)) {}

  std::string path;                  // dotted, e.g. "spatial.alpha"
  Target target;                     // the member it fills; its current value is the default
  std::string help;                  // one line, printed as a comment by dump_config
  std::vector<std::string> choices;  // allowed values of a string field (empty: any)
};

using ConfigSchema = std::vector<ConfigField>;

// Reads `file` (if not empty) and then `overrides` ("a.b=value", value in YAML syntax) into the
// schema's targets. Errors: "FILE:LINE: unknown key 'a.c'", "FILE:LINE: a.b: expected a number,
// got 'x'", "a.b=x: …" for an override, a value outside `choices`.
void load_config(const ConfigSchema& schema, const std::filesystem::path& file,
                 std::span<const std::string> overrides);

// The schema's current values as YAML, nested by path; with comments it is the reference
// config that `--dump-config` prints, without it is what a run stores.
std::string dump_config(const ConfigSchema& schema, bool with_comments = true);

// Applies a config stored as YAML text (dump_config's output) to `schema`'s targets, with the
// same checks as load_config; `origin` names it in errors.
void apply_config_text(const ConfigSchema& schema, const std::string& yaml,
                       const std::string& origin);

}  // namespace dancepro::io
