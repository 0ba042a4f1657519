#include "store_command.hpp"

#include <ostream>

#include <fmt/format.h>

#include <crashsweep/store/store.hpp>

#include "exit_code.hpp"

namespace crashsweep::cli {

int run_store_check(const std::filesystem::path& path, std::ostream& out, std::ostream& err) {
  if (!std::filesystem::exists(path)) {
    err << "crashsweep store check: no store at " << path.string() << '\n';
    return kExitInvalidInput;
  }
  try {
    const store::Store store(path, store::StoreOptions{.read_only = true, .check_pages = true});
    const store::StoreCheck found = store.check();
    if (found.problems.empty()) {
      out << fmt::format(
          "{}: sound: {} jobs, {} cases, {} results; integrity ok; every done case "
          "has its one terminal result, no orphan results\n",
          path.string(), found.jobs, found.cases, found.results);
      return kExitOk;
    }
    out << fmt::format("{}: {} problem(s):\n", path.string(), found.problems.size());
    for (const std::string& problem : found.problems) out << "  " << problem << '\n';
    return kExitCasesFailed;
  } catch (const store::UnusableStore& error) {
    err << "crashsweep store check: " << error.what() << '\n';
    return kExitInvalidInput;
  } catch (const store::StoreError& error) {
    err << "crashsweep store check: " << error.what() << '\n';
    return kExitServiceUnavailable;
  }
}

int run_store_backup(const std::filesystem::path& path, const std::filesystem::path& destination,
                     std::ostream& out, std::ostream& err) {
  if (!std::filesystem::exists(path)) {
    err << "crashsweep store backup: no store at " << path.string() << '\n';
    return kExitInvalidInput;
  }
  if (std::filesystem::exists(destination)) {
    err << "crashsweep store backup: " << destination.string() << " exists; give a new file\n";
    return kExitInvalidInput;
  }
  try {
    const store::Store store(path, store::StoreOptions{.read_only = true, .check_pages = true});
    const std::int64_t pages = store.backup(destination);
    out << fmt::format("{} -> {}: {} pages copied, the copy checked\n", path.string(),
                       destination.string(), pages);
    return kExitOk;
  } catch (const store::UnusableStore& error) {
    err << "crashsweep store backup: " << error.what() << '\n';
    return kExitInvalidInput;
  } catch (const store::StoreError& error) {
    err << "crashsweep store backup: " << error.what() << '\n';
    return kExitServiceUnavailable;
  }
}

}  // namespace crashsweep::cli
