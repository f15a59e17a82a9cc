#include "dancepro/train/run_directory.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"

namespace dancepro::train {

RunDirectory create_run_directory(const std::filesystem::path& root, const std::string& config_yaml) {
  RunDirectory run{root};
  if (std::filesystem::exists(run.config()))
    throw Error(root.string(), "already holds a run; continue it with --resume " + root.string() +
                                   " or choose another --run-dir");
  std::error_code error;
  std::filesystem::create_directories(root, error);
  if (error) throw Error(root.string(), "cannot create the run directory: " + error.message());
  io::write_file_atomically(run.config(), config_yaml);
  return run;
}

RunDirectory open_run_directory(const std::filesystem::path& root) {
  RunDirectory run{root};
  if (!std::filesystem::is_regular_file(run.config()))
    throw Error(root.string(), "is not a run directory (no config.yaml)");
  return run;
}

std::string read_run_config(const RunDirectory& run) {
  std::ifstream in(run.config());
  if (!in) throw Error(run.config().string(), "cannot read the run's config");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

RunStart start_run(const io::ConfigSchema& schema, const std::string& config_file,
                   const std::string& run_dir, const std::string& resume_dir,
                   std::span<const std::string> overrides, const std::function<void()>& check) {
  if (run_dir.empty() == resume_dir.empty())
    throw Error("give either --run-dir DIR (a new run) or --resume DIR (continue one)");
  if (!resume_dir.empty()) {
    if (!config_file.empty())
      throw Error("--resume takes the run's own config.yaml; pass changes as key=value instead of --config");
    RunStart start{open_run_directory(resume_dir), {}, true};
    io::load_config(schema, start.run.config(), overrides);
    check();
    start.config_yaml = io::dump_config(schema, /*with_comments=*/false);
    return start;
  }
  io::load_config(schema, config_file, overrides);
  check();
  const RunDirectory run{run_dir};
  if (std::filesystem::exists(run.config()))  // say so now, before the data is loaded
    throw Error(run_dir, "already holds a run; continue it with --resume " + run_dir + " or choose another --run-dir");
  return {run, io::dump_config(schema, /*with_comments=*/false), false};
}

void prepare_run_directory(const RunDirectory& run, const std::string& config_yaml, bool resume) {
  if (!resume) {
    create_run_directory(run.root, config_yaml);
    return;
  }
  if (read_run_config(run) != config_yaml) io::write_file_atomically(run.config(), config_yaml);
}

}  // namespace dancepro::train
