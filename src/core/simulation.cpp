#include "ibmfem/core/simulation.h"

#include <cmath>
#include <sstream>

namespace ibmfem {

namespace {
std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}
}  // namespace

SimulationDiverged::SimulationDiverged(long step, double time, const std::string& cause)
    : std::runtime_error("step " + std::to_string(step) + " (t = " + fmt(time) + " s): " + cause),
      step_(step), time_(time), cause_(cause) {}

void applyInitialCondition(const InitialParams& ic, FluidSolver& fluid) {
  const Grid& g = fluid.grid();
  const double lx = ic.wavelength > 0 ? ic.wavelength : g.length(0);
  const double ly = ic.wavelength > 0 ? ic.wavelength : g.length(1);
  for (int a = 0; a < 2; ++a)
    for (int j = -1; j <= g.ny + 1; ++j)
      for (int i = -1; i <= g.nx + 1; ++i) {
        const Vec2 x = g.position(i, j, faceOf(a));
        double v = 0.0;
        switch (ic.type) {
          case InitialParams::Type::Rest: v = 0.0; break;
          case InitialParams::Type::Uniform: v = ic.velocity[a]; break;
          case InitialParams::Type::TaylorGreen: {
            const double kx = 2 * M_PI / lx, ky = 2 * M_PI / ly, amp = ic.velocity.x();
            // Divergence-free for any kx, ky: u = A sin(kx x) cos(ky y), v = -A (kx/ky) cos(kx x) sin(ky y).
            v = a == 0 ? amp * std::sin(kx * (x.x() - g.x0)) * std::cos(ky * (x.y() - g.y0))
                       : -amp * (kx / ky) * std::cos(kx * (x.x() - g.x0)) * std::sin(ky * (x.y() - g.y0));
            break;
          }
        }
        fluid.velocity()[a](i, j) = v;
      }
  fluid.applyBoundaryConditions();
}

Simulation::Simulation(const Scene& scene) : scene_(scene), fluid_(scene.grid, scene.fluid) {
  scene_.validate();
  applyInitialCondition(scene_.initial, fluid_);
}

double Simulation::chooseDt() const {
  if (!scene_.time.adaptive()) return scene_.time.dt;
  double dt = fluid_.stableDt(scene_.time.cfl);
  if (scene_.time.dt_max > 0) dt = std::min(dt, scene_.time.dt_max);
  return dt;
}

// One time step, in the order of the thesis's Fig. 2.2. The immersed-boundary phases (digitize,
// average, correct, retrieve traction, advance solid) join here as bodies are added.
void Simulation::step() {
  const double dt = chooseDt();
  fluid_.predict(dt);  // eq. 2.11
  fluid_.project(dt);  // eq. 2.12-2.13
  ++step_;
  last_dt_ = dt;
  checkHealth(dt);
}

void Simulation::checkHealth(double dt) {
  diag_ = fluid_.diagnose(dt);
  if (!diag_.finite) throw SimulationDiverged(step_, time(), "non-finite velocity or pressure (the flow blew up)");
  if (diag_.cfl > scene_.time.cfl_limit)
    throw SimulationDiverged(step_, time(), "CFL " + fmt(diag_.cfl) + " exceeds the limit time.cfl_limit = " +
                                                fmt(scene_.time.cfl_limit) + " (max speed " + fmt(diag_.max_speed) +
                                                " m/s)");
  if (diag_.viscous_number > 0.25)
    throw SimulationDiverged(step_, time(), "viscous number nu dt (1/dx^2 + 1/dy^2) = " + fmt(diag_.viscous_number) +
                                                " exceeds the AB2 limit 0.25");
  const double rel_div = diag_.max_divergence * dt;
  if (rel_div > 1e-8)
    throw SimulationDiverged(step_, time(), "projection lost continuity: max |div u| dt = " + fmt(rel_div) + " > 1e-8");
}

bool Simulation::outputDue() const {
  if (scene_.output.interval > 0) return time() + 1e-9 * scene_.output.interval >= next_output_time_;
  return step_ % scene_.output.every == 0;
}

void Simulation::run(double t_end, long max_steps, const std::function<void(const TimeSeriesRow&)>& on_row,
                     const std::function<void()>& on_progress) {
  if (step_ == 0 && on_row) {
    diag_ = fluid_.diagnose(chooseDt());
    on_row(currentRow());
    next_output_time_ = scene_.output.interval;
  }
  while (time() < t_end - 1e-12 * std::max(1.0, t_end) && (max_steps < 0 || step_ < max_steps)) {
    step();
    if (on_row && outputDue()) {
      on_row(currentRow());
      if (scene_.output.interval > 0)
        while (next_output_time_ <= time() + 1e-9 * scene_.output.interval) next_output_time_ += scene_.output.interval;
    }
    if (on_progress) on_progress();
  }
}

std::vector<std::string> Simulation::columns() const {
  return {"time [s]", "step", "dt [s]", "cfl [-]", "max_div_dt [-]", "kinetic_energy [J/m]", "max_speed [m/s]",
          "net_outflow [m^2/s]"};
}

TimeSeriesRow Simulation::currentRow() const {
  return {{time(), static_cast<double>(step_), last_dt_, diag_.cfl, diag_.max_divergence * last_dt_,
           fluid_.kineticEnergy(), diag_.max_speed, fluid_.boundary().netOutflow(fluid_.velocity())}};
}

}  // namespace ibmfem
