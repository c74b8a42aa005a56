// Offline bag output (see run_recorder.h).
#include "ibmfem/ros/run_recorder.h"

namespace ibmfem_ros {

RunRecorder::RunRecorder(const std::string& path, const ibmfem::Simulation& sim, const RunRecorderOptions& opt)
    : opt_(opt), bag_(path, TopicNames::under(opt.ns)) {
  const double rates[kGroupCount] = {opt.mesh_rate, opt.coefficients_rate, opt.vorticity_rate, opt.status_rate};
  for (int g = 0; g < kGroupCount; ++g) schedule_[g].rate = rates[g];
  bag_.writeScene(sim);
}

void RunRecorder::afterStep(const ibmfem::Simulation& sim, double wall_time) {
  GroupSet due{};
  bool any = false;
  for (int g = 0; g < kGroupCount; ++g) any |= (due[g] = schedule_[g].due(sim.time(), sim.stepCount(), sim.lastDt()));
  if (!any) return;
  RunInfo info;
  info.wall_time = wall_time;
  bag_.write(buildFrame(sim, due, true, info, opt_.conversion));
}

void RunRecorder::finish(const ibmfem::Simulation& sim, bool diverged, const std::string& cause, double wall_time) {
  RunInfo info;
  info.state = diverged ? ibmfem::Status::DIVERGED : ibmfem::Status::FINISHED;
  info.cause = cause;
  info.wall_time = wall_time;
  bag_.write(buildFrame(sim, GroupSet{false, false, false, true}, false, info, opt_.conversion));
  bag_.close();
}

long RunRecorder::messages() const {
  long n = 0;
  for (const auto& kv : bag_.counts()) n += kv.second;
  return n;
}

}  // namespace ibmfem_ros
