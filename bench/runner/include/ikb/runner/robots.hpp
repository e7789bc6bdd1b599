#pragma once
// The robots: every folder of models/ that holds robot.yaml (the robot as a scenario fragment;
// docs/design.md "A robot = a folder"). `ikbench bench NAME`, the report's robot sections and the
// tests that walk every robot find them here, so a new folder reaches them without a list to edit.
#include <filesystem>
#include <string>
#include <vector>

namespace ikb {

struct RobotFolder {
  std::string name;             // the folder's name: what `ikbench bench NAME` takes
  std::string title;            // README.md's first heading without a trailing " model" (else the name)
  std::filesystem::path dir;
};

// By name. Nothing (no error) for a missing `models` folder.
std::vector<RobotFolder> robot_folders(const std::filesystem::path& models);

}  // namespace ikb
