// Scene sections for immersed bodies: bodies, ib, snapshots (see docs/scenes.md).
#include <filesystem>

#include "ibmfem/core/scene.h"
#include "ibmfem/core/scene_sections.h"

namespace ibmfem {

namespace {

Vec2 vec2(YamlMap& m, const std::string& key, const Vec2& fallback) {
  const auto v = m.numbers(key, 2, {fallback.x(), fallback.y()});
  return {v[0], v[1]};
}

void parseShape(YamlMap s, BodyParams& b, const std::string& scene_dir) {
  const std::string type = s.choice("type", {"naca", "circle", "polygon"}, "");
  if (type == "naca") {
    b.shape = BodyParams::Shape::Naca;
    b.naca.code = s.string("code", "0012");
    b.naca.chord = s.number("chord", 1.0);
    b.naca.angle_of_attack_deg = s.number("angle_of_attack", 0.0);
    b.naca.leading_edge = vec2(s, "leading_edge", Vec2(0, 0));
    b.naca.pivot_chord_fraction = s.number("pivot", 0.0);
    b.naca.n_points = s.integer("points", 200);
    b.naca.spacing = s.number("spacing", 0.0);
    b.naca.cosine_spacing = s.boolean("cosine_spacing", true);
  } else if (type == "circle") {
    b.shape = BodyParams::Shape::Circle;
    b.circle.center = vec2(s, "center", Vec2(0, 0));
    b.circle.radius = s.number("radius");
    b.circle.n_points = s.integer("points", 128);
  } else {
    b.shape = BodyParams::Shape::Polygon;
    b.polygon_file = s.string("file");
    if (!b.polygon_file.empty() && b.polygon_file[0] != '/')
      b.polygon_file = (std::filesystem::path(scene_dir) / b.polygon_file).string();
  }
  s.rejectUnknownKeys();
}

void parseMotion(YamlMap m, BodyParams& b) {
  const std::string type = m.choice("type", {"fixed", "prescribed", "heave"}, "fixed");
  if (type == "prescribed") {
    b.motion = BodyParams::Motion::Prescribed;
    b.rigid.velocity = vec2(m, "velocity", Vec2(0, 0));
    b.rigid.omega = m.number("angular_velocity", 0.0);
    b.rigid.center = vec2(m, "center", Vec2(0, 0));
  } else if (type == "heave") {
    b.motion = BodyParams::Motion::Heave;
    b.heave_amplitude = m.number("amplitude");
    b.heave_frequency = m.number("frequency");
  }
  m.rejectUnknownKeys();
}

}  // namespace

void parseBodySections(YamlMap& root, Scene& s) {
  const std::string dir = std::filesystem::path(s.source_path).parent_path().string();
  int n = 0;
  for (YamlMap b : root.list("bodies")) {
    BodyParams p;
    p.name = b.string("name", "body" + std::to_string(n));
    parseShape(b.map("shape"), p, dir);
    if (b.has("motion")) parseMotion(b.map("motion"), p);
    if (b.has("moment_center")) {
      p.moment_center = vec2(b, "moment_center", Vec2(0, 0));
      p.moment_center_given = true;
    }
    p.reference_length = b.number("reference_length", 0.0);
    b.rejectUnknownKeys();
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      throw SceneError("bodies[" + std::to_string(n) + "]", e.what());
    }
    for (const BodyParams& other : s.bodies)
      if (other.name == p.name) throw SceneError("bodies[" + std::to_string(n) + "].name", "'" + p.name + "' is used twice");
    s.bodies.push_back(p);
    ++n;
  }
  if (root.has("ib")) {
    YamlMap ib = root.map("ib");
    s.ib.second_stage_correction = ib.boolean("correction", true);
    s.ib.domain = ib.choice("domain", {"global", "small"}, "global") == "small" ? IbParams::Domain::Small
                                                                              : IbParams::Domain::Global;
    s.ib.margin_cells = ib.integer("margin", 6);
    s.ib.solver = ib.choice("solver", {"cholmod", "fft"}, "cholmod") == "fft" ? PoissonMethod::Fft : PoissonMethod::Cholmod;
    s.ib.digitizer.band_cells = ib.number("band", 4.0);
    ib.rejectUnknownKeys();
    try {
      s.ib.validate();
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      throw SceneError("ib", msg);
    }
  }
  if (root.has("snapshots")) {
    YamlMap sn = root.map("snapshots");
    if (sn.has("times")) {
      const YAML::Node t = sn.node()["times"];
      if (!t.IsSequence()) throw SceneError(sn.keyPath("times"), "expected a list of times");
      s.snapshots.times = sn.numbers("times", t.size());
    }
    s.snapshots.interval = sn.number("interval", 0.0);
    s.snapshots.vorticity_scale = sn.number("vorticity_scale", 10.0);
    if (!(s.snapshots.vorticity_scale > 0)) throw SceneError(sn.keyPath("vorticity_scale"), "must be > 0");
    if (s.snapshots.interval < 0) throw SceneError(sn.keyPath("interval"), "must be >= 0");
    sn.rejectUnknownKeys();
  }
  const Vec2 inlet_centre(s.grid.x0 + 0.5 * s.grid.dx, s.grid.y0 + 0.5 * s.grid.length(1));
  s.pressure_reference = root.has("pressure_reference") ? vec2(root, "pressure_reference", inlet_centre) : inlet_centre;
}

}  // namespace ibmfem

namespace ibmfem {

void emitBodySections(YAML::Emitter& e, const Scene& s) {
  auto v2 = [](const Vec2& v) { return std::vector<double>{v.x(), v.y()}; };
  if (!s.bodies.empty()) {
    e << YAML::Key << "bodies" << YAML::Value << YAML::BeginSeq;
    for (const BodyParams& b : s.bodies) {
      e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << b.name;
      e << YAML::Key << "shape" << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (b.shape == BodyParams::Shape::Naca) {
        e << YAML::Key << "type" << YAML::Value << "naca" << YAML::Key << "code" << YAML::Value << YAML::DoubleQuoted
          << b.naca.code << YAML::Key << "chord" << YAML::Value << b.naca.chord << YAML::Key << "angle_of_attack"
          << YAML::Value << b.naca.angle_of_attack_deg << YAML::Key << "leading_edge" << YAML::Value << YAML::Flow
          << v2(b.naca.leading_edge) << YAML::Key << "pivot" << YAML::Value << b.naca.pivot_chord_fraction
          << YAML::Key << "points" << YAML::Value << b.naca.n_points << YAML::Key << "spacing" << YAML::Value
          << b.naca.spacing << YAML::Key << "cosine_spacing" << YAML::Value << b.naca.cosine_spacing;
      } else if (b.shape == BodyParams::Shape::Circle) {
        e << YAML::Key << "type" << YAML::Value << "circle" << YAML::Key << "center" << YAML::Value << YAML::Flow
          << v2(b.circle.center) << YAML::Key << "radius" << YAML::Value << b.circle.radius << YAML::Key << "points"
          << YAML::Value << b.circle.n_points;
      } else {
        e << YAML::Key << "type" << YAML::Value << "polygon" << YAML::Key << "file" << YAML::Value << b.polygon_file;
      }
      e << YAML::EndMap;
      e << YAML::Key << "motion" << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (b.motion == BodyParams::Motion::Fixed) e << YAML::Key << "type" << YAML::Value << "fixed";
      if (b.motion == BodyParams::Motion::Prescribed)
        e << YAML::Key << "type" << YAML::Value << "prescribed" << YAML::Key << "velocity" << YAML::Value << YAML::Flow
          << v2(b.rigid.velocity) << YAML::Key << "angular_velocity" << YAML::Value << b.rigid.omega << YAML::Key
          << "center" << YAML::Value << YAML::Flow << v2(b.rigid.center);
      if (b.motion == BodyParams::Motion::Heave)
        e << YAML::Key << "type" << YAML::Value << "heave" << YAML::Key << "amplitude" << YAML::Value
          << b.heave_amplitude << YAML::Key << "frequency" << YAML::Value << b.heave_frequency;
      e << YAML::EndMap;
      if (b.moment_center_given) e << YAML::Key << "moment_center" << YAML::Value << YAML::Flow << v2(b.moment_center);
      if (b.reference_length > 0) e << YAML::Key << "reference_length" << YAML::Value << b.reference_length;
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::Key << "ib" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "correction" << YAML::Value
    << s.ib.second_stage_correction << YAML::Key << "domain" << YAML::Value
    << (s.ib.domain == IbParams::Domain::Small ? "small" : "global") << YAML::Key << "margin" << YAML::Value << s.ib.margin_cells << YAML::Key
    << "solver" << YAML::Value << (s.ib.solver == PoissonMethod::Fft ? "fft" : "cholmod") << YAML::Key << "band"
    << YAML::Value << s.ib.digitizer.band_cells << YAML::EndMap;
  e << YAML::Key << "snapshots" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "times" << YAML::Value
    << YAML::Flow << s.snapshots.times << YAML::Key << "interval" << YAML::Value << s.snapshots.interval << YAML::Key
    << "vorticity_scale" << YAML::Value << s.snapshots.vorticity_scale << YAML::EndMap;
  e << YAML::Key << "pressure_reference" << YAML::Value << YAML::Flow << v2(s.pressure_reference);
}

}  // namespace ibmfem
