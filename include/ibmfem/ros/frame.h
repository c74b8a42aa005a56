#pragma once
// One publication tick: every message the simulation produced at a step boundary, built on the
// physics thread (conversions only) and handed to the publisher / recorder. Plus the schedule that
// decides which topic groups are due at a step.
#include <array>
#include <string>
#include <vector>

#include <geometry_msgs/WrenchStamped.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <visualization_msgs/Marker.h>

#include "ibmfem/ros/conversions.h"

namespace ibmfem_ros {

/// Topic groups that share a publication rate.
enum Group { kMeshGroup = 0, kCoefficientsGroup, kVorticityGroup, kStatusGroup, kGroupCount };
using GroupSet = std::array<bool, kGroupCount>;

/// When a group is published: every 1/rate simulated seconds when rate > 0, else every `every` steps.
struct PublishSchedule {
  double rate = 0.0;  ///< per simulated second
  int every = 1;      ///< steps, used when rate == 0
  double next = -1.0; ///< next due simulated time (rate mode); < 0: not started
  /// True when the group is due after the step that reached time t (step count `step`, last dt).
  /// Simulated time 0 (before the first step) is never due.
  bool due(double t, long step, double dt);
  /// Restarts the rate clock at time t (after a rate change): the next tick is t + 1/rate.
  void restart(double t) { next = rate > 0 ? t + 1.0 / rate : -1.0; }
};

/// Absolute topic names (node namespace + relative name) of everything the node publishes.
struct TopicNames {
  std::string mesh, outline, coefficients, force, vorticity, vorticity_raw, solid_state, status,
      parameter_changes, scene;
  /// All under a namespace, e.g. "/ibmfem" -> "/ibmfem/mesh"; "" or "/" -> "/mesh".
  static TopicNames under(const std::string& ns);
};

struct Frame {
  double time = 0.0;
  bool clock_only = false;  ///< only advances /clock
  std::vector<visualization_msgs::Marker> mesh, outline;
  std::vector<ibmfem::Coefficients> coefficients;
  std::vector<geometry_msgs::WrenchStamped> force;
  std::vector<ibmfem::SolidState> solid_state;
  std::vector<sensor_msgs::Image> vorticity, vorticity_raw;
  std::vector<ibmfem::Status> status;
  std::vector<ibmfem::ParameterChange> parameter_changes;
  std::vector<std_msgs::String> scene;
  bool empty() const;
};

/// Builds the messages of the due groups. Vorticity images are computed only when `want_vorticity`
/// (someone subscribes or a recorder runs) -- they cost a pass over the grid.
Frame buildFrame(const ibmfem::Simulation& sim, const GroupSet& due, bool want_vorticity, const RunInfo& info,
                 const ConversionOptions& opt);

}  // namespace ibmfem_ros
