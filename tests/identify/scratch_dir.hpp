#pragma once
// A test fixture with its own scratch directory (removed after each test), for the identify
// command's end-to-end tests.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace flatarm::identify::testing {

class ScratchDirTest : public ::testing::Test {
 protected:
  explicit ScratchDirTest(const char* prefix) : prefix_(prefix) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / (prefix_ + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }

  std::string prefix_;
  std::filesystem::path dir_;
};

}  // namespace flatarm::identify::testing
