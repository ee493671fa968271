// The UxAS examples in scenarios/uxas/ (paths, which ones the planners
// solve) and scratch folders built from them.
#pragma once

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace spaplan::testing {

inline std::string uxas_dir(const std::string& name) { return std::string(SPAPLAN_SOURCE_DIR) + "/scenarios/uxas/" + name; }

inline const std::vector<std::string>& uxas_folders() {
  static const std::vector<std::string> names = {"assign-tasks",    "firefight",       "heatmap-temporal",
                                                 "temporal-test-1", "temporal-test-2", "temporal-test-3",
                                                 "temporal-test-4", "waterway-search"};
  return names;
}

// The folders whose TaskRelationships use only operators the planners
// support (temporal-test-3 uses `~`, temporal-test-4 a time window).
inline const std::vector<std::string>& solvable_uxas_folders() {
  static const std::vector<std::string> names = {"assign-tasks",    "firefight",       "heatmap-temporal",
                                                 "temporal-test-1", "temporal-test-2", "waterway-search"};
  return names;
}

// A scratch folder, removed with its contents at scope exit.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("spaplan-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string str() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::filesystem::create_directories((path_ / name).parent_path());
    std::ofstream(path_ / name, std::ios::binary) << text;
  }
  // Copies the files of a UxAS example folder (recursively).
  void copy_from(const std::string& example) const {
    std::filesystem::copy(uxas_dir(example), path_, std::filesystem::copy_options::recursive);
  }
  void remove(const std::string& name) const { std::filesystem::remove(path_ / name); }

 private:
  std::filesystem::path path_;
};

}  // namespace spaplan::testing
