#include "dancepro/io/tool.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "dancepro/io/atomic_file.hpp"
#include "dancepro/io/error.hpp"
#include "dancepro/io/utf8.hpp"

namespace dancepro::io {

namespace {

// One line on stderr, whole: a message may quote bytes of a file (a NUL would end it for
// printf, a newline would make two lines) or a file name that is not UTF-8.
void print_line(const char* prefix, std::string_view message) {
  const std::string text = std::string(prefix) + printable(message) + "\n";
  std::fwrite(text.data(), 1, text.size(), stderr);
}

// CLI11's message for arguments it did not expect, in the order given (CLI::ExtrasError joins
// them in reverse).
std::string unexpected_arguments(const std::vector<std::string>& arguments) {
  std::string text = arguments.size() > 1 ? "The following arguments were not expected:"
                                          : "The following argument was not expected:";
  for (const std::string& argument : arguments) text += " " + argument;
  return text;
}

}  // namespace

int run_tool(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  install_interrupt_cleanup();
  // CLI11 checks required options before it reports the arguments it did not expect, so a
  // mistyped flag hid behind "--out is required". The extras are collected instead and
  // reported first, whatever else is wrong.
  app.allow_extras();
  try {
    app.parse(argc, argv);
    if (!app.remaining().empty()) {
      print_line("error: ", unexpected_arguments(app.remaining()));
      return kExitBadInput;
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_line("error: ", app.remaining().empty() ? std::string(e.what()) : unexpected_arguments(app.remaining()));
    return kExitBadInput;
  }
  try {
    return body();
  } catch (const Error& e) {
    print_line("error: ", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    print_line("error: ", "out of memory");
    return 1;
  } catch (const std::exception& e) {
    print_line("internal error: ", e.what());
    return 1;
  }
}

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

}  // namespace dancepro::io
