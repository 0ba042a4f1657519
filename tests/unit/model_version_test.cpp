// The model version covers the model: every data file (the constants moved out of C++ among
// them) and the sources of the libraries that compute a case. A store never reuses a result that
// other physics computed, and says so.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <crashsweep/service/model_version.hpp>
#include <crashsweep/sim/contact_table.hpp>
#include <crashsweep/store/store.hpp>
#include <crashsweep/study/job_file.hpp>

#include "build_paths.hpp"
#include "temp_dir.hpp"

namespace crashsweep {
namespace {

namespace fs = std::filesystem;

// what cmake/HashSources.cmake prints for the model's sources under `root`
std::string source_hash(const fs::path& root) {
  const std::string command = std::string(CRASHSWEEP_CMAKE_COMMAND) + " -DROOT=" + root.string() +
                              " -DDIRS=" + CRASHSWEEP_MODEL_SOURCE_DIRS + " -DPRINT=ON -P " +
                              CRASHSWEEP_SOURCE_DIR + "/cmake/HashSources.cmake 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 256> buffer{};
  while (pipe && fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) out += buffer.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// the model's source folders copied under `root`
void copy_sources(const fs::path& root) {
  const std::string dirs = CRASHSWEEP_MODEL_SOURCE_DIRS;
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(',', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    fs::create_directories((root / dir).parent_path());
    fs::copy(fs::path(CRASHSWEEP_SOURCE_DIR) / dir, root / dir, fs::copy_options::recursive);
    start = end + 1;
  }
}

// $CRASHSWEEP_DATA_DIR for a scope
class DataDir {
 public:
  explicit DataDir(const fs::path& dir) { setenv("CRASHSWEEP_DATA_DIR", dir.c_str(), 1); }
  ~DataDir() { unsetenv("CRASHSWEEP_DATA_DIR"); }
  DataDir(const DataDir&) = delete;
  DataDir& operator=(const DataDir&) = delete;
};

TEST(ModelVersion, TheBuildsSourceHashIsThatOfTheSourcesItWasBuiltFrom) {
  const std::string hash = source_hash(CRASHSWEEP_SOURCE_DIR);
  ASSERT_EQ(hash.size(), 16U) << hash;
  EXPECT_EQ(hash, service::model_source_hash());
}

TEST(ModelVersion, AChangedPhysicsSourceChangesTheSourceHash) {
  const testing::TempDir dir;
  copy_sources(dir.path());
  EXPECT_EQ(source_hash(dir.path()), service::model_source_hash());  // a copy is the same
  // one character of one physics file
  std::ofstream(dir.path() / "common/sim/src/penalty_contacts.cpp", std::ios::app) << ' ';
  const std::string changed = source_hash(dir.path());
  ASSERT_EQ(changed.size(), 16U) << changed;
  EXPECT_NE(changed, service::model_source_hash());
  // and the version, with it: every case key changes
  EXPECT_EQ(service::model_version(), service::model_version_with(service::model_source_hash()));
  EXPECT_NE(service::model_version_with(changed), service::model_version());
  // and a new file in a criteria folder counts too
  copy_sources(dir.path() / "again");
  std::ofstream(dir.path() / "again/common/criteria/src/new_criterion.cpp") << "// new\n";
  EXPECT_NE(source_hash(dir.path() / "again"), service::model_source_hash());
}

TEST(ModelVersion, AChangedModelConstantChangesTheVersion) {
  const std::string shipped = service::model_version();
  ASSERT_EQ(shipped.size(), 16U);
  const testing::TempDir dir;
  // the model folder holds the ride model's as planar/
  fs::copy(sim::model_data_dir(), dir.path() / "data", fs::copy_options::recursive);
  const DataDir data(dir.path() / "data");
  // the same files elsewhere are the same model
  EXPECT_EQ(service::model_version(), shipped);
  // the rider's muscle tone before the impact, a constant once written in C++
  const fs::path scene = dir.path() / "data" / "scene.toml";
  std::ifstream in(scene);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("alert_tone = 20.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 17, "alert_tone = 20.5");
  std::ofstream(scene) << text;
  EXPECT_NE(service::model_version(), shipped);
}

TEST(ModelVersion, AStoreReusesNoResultOfAnotherModelVersionAndSaysSo) {
  const testing::TempDir dir;
  store::Store store(dir.path() / "crashsweep.db");
  const study::Job table =
      study::load_job(fs::path(CRASHSWEEP_SOURCE_DIR) / "jobs" / "thesis-table-7-1.toml");
  const store::JobSummary old_job = store.create_job(table, "model-old");
  std::vector<store::ResultRecord> results;
  for (std::int64_t i = 0; i < old_job.cases; ++i) {
    store::ResultRecord record;
    record.job_id = old_job.id;
    record.case_index = i;
    record.worker = "w";
    record.outcome.metrics.hic15_main = 1000.0;
    results.push_back(record);
  }
  ASSERT_EQ(store.record_outcomes(results), 9U);
  // the same job under the same model: all reused
  study::Job same = table;
  same.name = "same-model";
  EXPECT_EQ(store.create_job(same, "model-old").reused, 9);
  // under a new model: none reused, and every case is counted as computed by the other
  study::Job next = table;
  next.name = "new-model";
  const store::JobSummary new_job = store.create_job(next, "model-new");
  EXPECT_EQ(new_job.reused, 0);
  EXPECT_EQ(new_job.other_model_results, 9);
  EXPECT_EQ(store.pending_cases(new_job.id).size(), 9U);
}

}  // namespace
}  // namespace crashsweep
