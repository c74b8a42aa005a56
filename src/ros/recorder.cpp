// Bag recording through the rosbag C++ API (see recorder.h).
#include "ibmfem/ros/recorder.h"

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <stdexcept>

namespace ibmfem_ros {

BagRecorder::BagRecorder(const std::string& path, const TopicNames& topics) : path_(path), topics_(topics) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  try {
    bag_.open(path, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot open bag '" + path + "': " + e.what());
  }
  open_ = true;
}

BagRecorder::~BagRecorder() { close(); }

template <class M>
void BagRecorder::put(const std::string& topic, const ros::Time& t, const M& msg) {
  bag_.write(topic, t, msg);
  ++counts_[topic];
}

void BagRecorder::write(const Frame& f) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!open_ || f.clock_only) return;
  for (const auto& m : f.scene) put(topics_.scene, stampOf(f.time), m);
  for (const auto& m : f.parameter_changes) put(topics_.parameter_changes, m.header.stamp, m);
  for (const auto& m : f.mesh) put(topics_.mesh, m.header.stamp, m);
  for (const auto& m : f.outline) put(topics_.outline, m.header.stamp, m);
  for (const auto& m : f.solid_state) put(topics_.solid_state, m.header.stamp, m);
  for (const auto& m : f.coefficients) put(topics_.coefficients, m.header.stamp, m);
  for (const auto& m : f.force) put(topics_.force, m.header.stamp, m);
  for (const auto& m : f.vorticity) put(topics_.vorticity, m.header.stamp, m);
  for (const auto& m : f.vorticity_raw) put(topics_.vorticity_raw, m.header.stamp, m);
  for (const auto& m : f.status) put(topics_.status, m.header.stamp, m);
}

void BagRecorder::writeScene(const ibmfem::Simulation& sim) {
  Frame f;
  f.time = sim.time();
  std_msgs::String s;
  s.data = sim.scene().toYaml();
  f.scene.push_back(s);
  write(f);
}

void BagRecorder::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!open_) return;
  bag_.close();
  open_ = false;
}

bool BagRecorder::isOpen() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return open_;
}

std::map<std::string, long> BagRecorder::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

std::string defaultBagPath(const std::string& scene_name) {
  std::filesystem::path home;
  if (const char* rh = std::getenv("ROS_HOME")) home = rh;
  else if (const char* h = std::getenv("HOME")) home = std::filesystem::path(h) / ".ros";
  else home = "/tmp/.ros";
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d_%H%M%S", std::localtime(&now));
  return (home / "ibmfem" / (scene_name + "_" + stamp + ".bag")).string();
}

}  // namespace ibmfem_ros
