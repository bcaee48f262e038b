#include "lib/sim/simulation.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "closures/closure.h"
#include "lib/core/error.h"
#include "lib/core/particle_classes.h"
#include "lib/core/registry.h"
#include "lib/core/scene.h"
#include "lib/dem/arrangement.h"
#include "lib/dem/dem_scene.h"
#include "lib/gas/gas_scene.h"
#include "lib/io/binary.h"

namespace hotbed::sim {

void Ledger::add(const Ledger& o) {
  for (int c = 0; c < 3; ++c) {
    drag_to_particles[c] += o.drag_to_particles[c];
    drag_to_gas[c] += o.drag_to_gas[c];
  }
  heat_to_particles += o.heat_to_particles;
  heat_to_gas += o.heat_to_gas;
  production += o.production;
  boundary_in += o.boundary_in;
}

namespace {

/// The particles of the scene (arrangement, classes, temperatures) in a DemSystem configured by the
/// effects: contacts, rotation and gravity only where named; frozen particles need no DEM step.
ParticlePhase build_particles(const Scene& scene, const Pipeline& p, std::ostream* log, dem::ParticleSet* restored) {
  dem::DemParameters params = dem::dem_parameters_from_scene(scene);
  if (!p.has("gravity")) params.gravity = {0.0, 0.0, 0.0};
  params.contacts = p.has("contacts");
  params.rotation = p.has("rotation");
  ParticlePhase ph;
  ph.moving = p.moving();
  ph.heat_capacity = scene.real("particles.heat_capacity");
  if (!params.contacts) params.allow_unstable_dt = true;  // no contacts: the Rayleigh limit does not apply
  if (!ph.moving) params.allow_unstable_dt = true;        // never integrated: the DEM step plays no part
  if (restored) {  // a resumed run: the particles as they were saved, flags included
    if (log) *log << "particles: " << restored->size() << " from the checkpoint\n";
    ph.dem = std::make_unique<dem::DemSystem>(dem::build_dem_system(scene, std::move(*restored), params));
    return ph;
  }
  const dem::Arrangement arr = dem::build_arrangement(scene);
  const auto classes = particle_classes(scene);
  auto heat_of = [&](int c) {
    if (arr.class_names.empty() || classes.size() == 1) return classes.front().heat_production;
    for (const auto& k : classes)
      if (k.name == arr.class_names.at(static_cast<std::size_t>(c))) return k.heat_production;
    HOTBED_VERIFY(false, "particle class '" << arr.class_names.at(static_cast<std::size_t>(c)) << "' not in the scene");
    return 0.0;
  };
  dem::ParticleSet ps;
  ps.reserve(arr.size());
  const double rho = scene.real("particles.density"), T0 = scene.real("particles.initial_temperature");
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const int c = arr.class_index.empty() ? 0 : arr.class_index[i];
    const auto& x = arr.position[i];
    ps.add({x[0], x[1], x[2]}, arr.diameter[i], rho, c, T0, heat_of(c));
    if (!arr.velocity.empty()) ps.velocity.back() = {arr.velocity[i][0], arr.velocity[i][1], arr.velocity[i][2]};
  }
  if (log) *log << "particles: " << arr.description << "\n";
  if (!ph.moving)
    for (std::size_t i = 0; i < ps.size(); ++i) ps.set_frozen(i, true);
  ph.dem = std::make_unique<dem::DemSystem>(dem::build_dem_system(scene, std::move(ps), params));
  if (log && ph.moving) *log << "DEM time step: " << ph.dem->time_step_limits().to_json().dump(-1) << "\n";
  if (log && !ph.moving) *log << "particles are frozen (no particle_motion): no DEM step is taken\n";
  return ph;
}

}  // namespace

Simulation::Simulation(const Scene& scene, const Pipeline& pipeline, std::ostream* log, dem::ParticleSet* particles)
    : pipeline_(pipeline),
      monitor_(std::make_unique<closures::ValidityMonitor>(
          closures::parse_validity_policy(scene.string("closures.validity_policy")), log)) {
  State& s = state_;
  s.log = log;
  // ---- clock ----
  const bool gas = pipeline.gas();
  s.clock.dt_dem = scene.real("time.dt_dem");
  s.clock.dt = gas ? scene.real("time.dt_gas") : s.clock.dt_dem;
  s.clock.substeps = gas && pipeline.moving() ? std::lround(s.clock.dt / s.clock.dt_dem) : 1;

  // ---- the phases the effects need ----
  if (pipeline.particles()) s.particles = build_particles(scene, pipeline, log, particles);
  if (gas) {
    const bool g = pipeline.has("gravity");
    s.gas.emplace(gas::grid_from_scene(scene));
    GasPhase& G = *s.gas;
    G.flow = std::make_unique<gas::GasSolver>(gas::build_gas_solver(scene, g));  // its step is checked below, once the effects are set up
    G.density = scene.real("gas.density");
    G.viscosity = scene.real("gas.viscosity");
    G.heat_capacity = scene.real("gas.heat_capacity");
    G.conductivity = scene.real("gas.conductivity");
    G.gravity = G.flow->properties().gravity;
    G.eps = grid::Field(G.grid, grid::Location::cell, 1.0);
    G.eps_old = G.eps;
    G.beta = grid::FaceVector(G.grid);
    G.vp = grid::FaceVector(G.grid);
    G.source = grid::FaceVector(G.grid);
    G.H = grid::Field(G.grid, grid::Location::cell, 0.0);
    G.Tp = G.H;
    G.Q = G.H;
    G.T = grid::Field(G.grid, grid::Location::cell, scene.real("gas.initial_temperature"));
    if (pipeline.has("gas_energy"))
      G.energy = std::make_unique<thermal::GasEnergySolver>(
          thermal::GasEnergySolver::from_scene(scene, G.grid, monitor_.get()));
    if (log)
      *log << "gas grid: " << G.grid.nx() << " x " << G.grid.ny() << " x " << G.grid.nz() << " cells; dt_gas "
           << s.clock.dt << " s (limit " << G.flow->stable_dt() << " s)"
           << (s.clock.substeps > 1 ? "; " + std::to_string(s.clock.substeps) + " DEM sub-steps per gas step" : "")
           << "\n";
  }
  if (pipeline.mapped() && s.gas && s.particles) {
    std::array<bool, 3> periodic{};
    for (int a = 0; a < 3; ++a)
      periodic[a] = s.gas->flow->boundary(static_cast<grid::Side>(2 * a)).type == gas::BcType::periodic;
    s.map = std::make_unique<coupling::ParticleGridMap>(s.gas->grid, coupling::parse_kernel(scene.string("coupling.kernel")),
                                                       periodic, scene.real("coupling.smoothing_length"));
    if (log && s.map->smoothing_passes() > 0)
      *log << "mapping: kernel " << scene.string("coupling.kernel") << ", smoothing over "
           << s.map->smoothing_length() << " m (" << s.map->smoothing_passes() << " diffusion passes)\n";
    const auto& ps = s.particles->dem->particles();
    s.map->update(ps.position, ps.diameter);
  }
  if (s.particles) {
    const auto& ps = s.particles->dem->particles();
    s.x.volume.resize(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) s.x.volume[i] = ps.volume(i);
    s.x.eps.assign(ps.size(), 1.0);
    s.x.u.assign(ps.size(), dem::Vec3{});
    s.x.f_press.assign(ps.size(), dem::Vec3{});
    s.x.power.assign(ps.size(), 0.0);
  }

  need_slip_ = s.gas && (pipeline.has("drag") || pipeline.has("interphase_heat"));
  // ---- the effects, each set up from its own part of the scene ----
  effects_ = pipeline.instantiate();
  for (auto& e : effects_) {
    e->setup(scene, s);
    calls_[e->name()].fill(0);
    seconds_[e->name()].fill(0.0);
    for (Stage st : e->stages()) by_stage_[static_cast<int>(st)].push_back(e.get());
  }
  // The gas step against the gas solver's own limit on the field the first step starts from: the
  // effects have set the mapped porosity, and with it the inlet's interstitial velocity U / eps,
  // so this is what the first step would check (and refuse) -- here before it, so that
  // `hotbed scene check` refuses it as well.
  if (s.gas) gas::check_gas_time_step(scene, *s.gas->flow);
  if (s.gas && s.gas->energy) {
    const grid::FaceVector flux = s.gas->flow->superficial_velocity();
    s.gas->energy->check_time_step(s.clock.dt, flux, s.gas->eps, &scene);
  }
  initial_heat_ = heat_content();
}

Simulation::~Simulation() = default;

void Simulation::step() {
  State& s = state_;
  s.step = Ledger{};
  const bool moving = s.particles && s.particles->moving;
  for (int k = 0; k < kStageCount; ++k) {
    const Stage st = static_cast<Stage>(k);
    if (st == Stage::map_particles && s.map) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto& ps = s.particles->dem->particles();
      // The DEM may have re-sorted the particles: per-index scratch is rebuilt here every step.
      if (moving) {
        try {
          s.map->update(ps.position, ps.diameter);
        } catch (const CheckFailed& e) {
          std::ostringstream os;
          os << "run stopped at t = " << s.clock.time << " s (step " << s.clock.step << "): " << e.what();
          throw CheckFailed(os.str());
        }
        for (std::size_t i = 0; i < ps.size(); ++i) s.x.volume[i] = ps.volume(i);
      }
      if (need_slip_) {  // gas velocity at the particles, level n (Re for the drag and Nusselt closures)
        std::vector<double> c;
        for (int a = 0; a < 3; ++a) {
          s.map->gather_faces(a, s.gas->flow->velocity()[static_cast<grid::Axis>(a)], c);
          for (std::size_t i = 0; i < c.size(); ++i) (a == 0 ? s.x.u[i].x : a == 1 ? s.x.u[i].y : s.x.u[i].z) = c[i];
        }
      }
      seconds_["(mapping)"][k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (st == Stage::particle_coupling && moving) {
      auto& fe = s.particles->dem->mutable_particles().external_force;
      std::fill(fe.begin(), fe.end(), dem::Vec3{});
    }
    for (Effect* e : by_stage_[k]) {
      const auto t0 = std::chrono::steady_clock::now();
      e->act(st, s);
      seconds_[e->name()][k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++calls_[e->name()][k];
    }
  }
  s.clock.time = (s.clock.step + 1) * s.clock.dt;
  ++s.clock.step;
  s.total.add(s.step);
  check_finite();
}

void Simulation::check_finite() const {
  const State& s = state_;
  auto fail = [&](const std::string& field, const std::string& where, double v) {
    std::ostringstream os;
    os << "run stopped at t = " << s.clock.time << " s (step " << s.clock.step << "): " << field << " = " << v << " at "
       << where << ": the run is unstable (smaller time steps, or check the scene's forces and sources)";
    throw CheckFailed(os.str());
  };
  if (s.gas) {
    const GasPhase& G = *s.gas;
    for (int a = 0; a < 3; ++a) {
      const grid::Field& u = G.flow->velocity()[static_cast<grid::Axis>(a)];
      for (std::size_t f = 0; f < u.size(); ++f)
        if (!std::isfinite(u[f])) fail(std::string("gas velocity u_") + "xyz"[a], "face " + std::to_string(f), u[f]);
    }
    if (G.energy)
      for (std::size_t c = 0; c < G.T.size(); ++c)
        if (!std::isfinite(G.T[c]) || !(G.T[c] > 0.0)) fail("gas temperature T_g [K]", "cell " + std::to_string(c), G.T[c]);
  }
  if (s.particles) {
    const auto& ps = s.particles->dem->particles();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const dem::Vec3& v = ps.velocity[i];
      if (!std::isfinite(v.x + v.y + v.z)) fail("particle velocity [m/s]", "particle " + std::to_string(ps.id[i]), v.x + v.y + v.z);
      if (!std::isfinite(ps.temperature[i]) || !(ps.temperature[i] > 0.0))
        fail("particle temperature [K]", "particle " + std::to_string(ps.id[i]), ps.temperature[i]);
    }
  }
}

long Simulation::calls(const std::string& effect, Stage stage) const {
  auto it = calls_.find(effect);
  return it == calls_.end() ? 0 : it->second[static_cast<int>(stage)];
}

Json Simulation::calls_json() const {
  Json j = Json::object();
  for (const auto& [name, c] : calls_) {
    Json o = Json::object();
    for (int k = 0; k < kStageCount; ++k)
      if (c[k]) o[stage_name(static_cast<Stage>(k))] = c[k];
    j[name] = o;
  }
  return j;
}

Json Simulation::timing_json() const {
  Json j = Json::object();
  double total = 0.0;
  for (const auto& [name, t] : seconds_) {
    Json o = Json::object();
    for (int k = 0; k < kStageCount; ++k)
      if (t[k] > 0.0) {
        o[stage_name(static_cast<Stage>(k))] = t[k];
        total += t[k];
      }
    j[name] = o;
  }
  j["total_s"] = total;
  return j;
}

double Simulation::heat_content() const {
  const State& s = state_;
  double e = 0.0;
  if (s.gas && s.gas->energy) e += s.gas->energy->heat_content(s.gas->T, s.gas->eps);
  if (s.particles && pipeline_.has("particle_energy")) {
    const auto& ps = s.particles->dem->particles();
    for (std::size_t i = 0; i < ps.size(); ++i) e += ps.mass[i] * s.particles->heat_capacity * ps.temperature[i];
  }
  return e;
}

Json Simulation::EnergyBalance::to_json() const {
  Json j = Json::object();
  j["heat_content_initial_J"] = initial;
  j["heat_content_J"] = current;
  j["boundary_in_J"] = boundary_in;
  j["production_J"] = production;
  j["exchange_mismatch_J"] = exchange_mismatch;
  j["residual_J"] = residual;
  j["relative_residual"] = relative;
  return j;
}

Simulation::EnergyBalance Simulation::energy_balance() const {
  EnergyBalance b;
  b.initial = initial_heat_;
  b.current = heat_content();
  b.boundary_in = state_.total.boundary_in;
  b.production = state_.total.production;
  b.exchange_mismatch = std::fabs(state_.total.heat_to_gas + state_.total.heat_to_particles);
  b.residual = b.current - b.initial - b.boundary_in - b.production;
  const double scale = std::max({std::fabs(b.boundary_in) + b.production, 1e-300, 1e-300 * b.current});
  b.relative = std::fabs(b.residual) / scale;
  return b;
}

std::array<double, 3> Simulation::gas_momentum() const {
  std::array<double, 3> m{0, 0, 0};
  if (!state_.gas) return m;
  const GasPhase& G = *state_.gas;
  const double V = G.grid.cell_volume(), rho = G.density;
  const grid::FaceVector s = G.flow->superficial_velocity();
  for (int a = 0; a < 3; ++a) {
    const grid::Field& f = s[static_cast<grid::Axis>(a)];
    const auto e = f.extent();
    const int n = G.grid.cells()[a];
    for (int k = 0; k < e[2]; ++k)
      for (int j = 0; j < e[1]; ++j)
        for (int i = 0; i < e[0]; ++i) {
          const int q[3] = {i, j, k};
          if (q[a] == n || (q[a] == 0 && G.flow->boundary(static_cast<grid::Side>(2 * a)).type != gas::BcType::periodic))
            continue;  // boundary faces carry prescribed values; face n of a periodic axis is face 0
          m[a] += rho * f(i, j, k) * V;
        }
  }
  return m;
}

std::array<double, 3> Simulation::particle_momentum() const {
  std::array<double, 3> m{0, 0, 0};
  if (!state_.particles) return m;
  const auto& ps = state_.particles->dem->particles();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    m[0] += ps.mass[i] * ps.velocity[i].x;
    m[1] += ps.mass[i] * ps.velocity[i].y;
    m[2] += ps.mass[i] * ps.velocity[i].z;
  }
  return m;
}

Json Simulation::report() const {
  Json j = Json::object();
  for (const auto& e : effects_) {
    Json r = e->report(state_);
    if (r.type() != Json::Type::null) j[e->name()] = r;
  }
  return j;
}

// ---- checkpoints ------------------------------------------------------------------------------

namespace {

void put_ledger(BinaryWriter& w, const Ledger& l) {
  for (int c = 0; c < 3; ++c) w.put(l.drag_to_particles[c]);
  for (int c = 0; c < 3; ++c) w.put(l.drag_to_gas[c]);
  w.put(l.heat_to_particles);
  w.put(l.heat_to_gas);
  w.put(l.production);
  w.put(l.boundary_in);
}

void get_ledger(BinaryReader& r, Ledger& l) {
  for (int c = 0; c < 3; ++c) l.drag_to_particles[c] = r.get<double>();
  for (int c = 0; c < 3; ++c) l.drag_to_gas[c] = r.get<double>();
  l.heat_to_particles = r.get<double>();
  l.heat_to_gas = r.get<double>();
  l.production = r.get<double>();
  l.boundary_in = r.get<double>();
}

void put_faces(BinaryWriter& w, const grid::FaceVector& f) {
  for (int c = 0; c < 3; ++c) w.put_vector(f[static_cast<grid::Axis>(c)].data());
}

void get_faces(BinaryReader& r, grid::FaceVector& f, const char* what) {
  for (int c = 0; c < 3; ++c) {
    grid::Field& x = f[static_cast<grid::Axis>(c)];
    r.get_vector(x.data(), x.size(), what);
  }
}

}  // namespace

void Simulation::save(BinaryWriter& w) const {
  const State& s = state_;
  w.tag("sim ");
  w.put(s.clock.time);
  w.put(s.clock.dt);
  w.put(s.clock.dt_dem);
  w.put(s.clock.substeps);
  w.put(s.clock.step);
  w.put_bool(s.gas.has_value());
  w.put_bool(s.particles.has_value());
  if (s.gas) {
    const GasPhase& G = *s.gas;
    for (const grid::Field* f : {&G.T, &G.eps, &G.eps_old, &G.H, &G.Tp, &G.Q}) w.put_vector(f->data());
    put_faces(w, G.beta);
    put_faces(w, G.vp);
    put_faces(w, G.source);
    w.put_bool(G.exchange_heat);
    G.flow->save(w);
  }
  if (s.particles) s.particles->dem->save(w);
  const Exchange& X = s.x;
  w.put_vector(X.volume);
  w.put_vector(X.eps);
  w.put_vector(X.u);
  w.put_vector(X.f_press);
  w.put_vector(X.G_drag);
  w.put_vector(X.K_drag);
  w.put_vector(X.power);
  w.put_vector(X.G_heat);
  w.put_vector(X.K_heat);
  w.put_vector(X.heat_in);
  w.put_bool(X.heat_exchanged);
  put_ledger(w, s.step);
  put_ledger(w, s.total);
  w.put(s.drag_scale);
  w.put(initial_heat_);
  w.put<std::uint64_t>(calls_.size());
  for (const auto& [name, c] : calls_) {
    w.put_string(name);
    for (long v : c) w.put(v);
  }
  w.put<std::uint64_t>(effects_.size());
  for (const auto& e : effects_) {
    w.put_string(e->name());
    e->save(w);
  }
}

void Simulation::restore(BinaryReader& r) {
  State& s = state_;
  r.tag("sim ");
  Clock c;
  c.time = r.get<double>();
  c.dt = r.get<double>();
  c.dt_dem = r.get<double>();
  c.substeps = r.get<long>();
  c.step = r.get<long>();
  if (c.dt != s.clock.dt || c.dt_dem != s.clock.dt_dem || c.substeps != s.clock.substeps)
    r.fail("the time steps differ from the scene's");
  if (c.step < 0 || !std::isfinite(c.time)) r.fail("the step count or time is invalid");
  s.clock = c;
  if (r.get_bool() != s.gas.has_value() || r.get_bool() != s.particles.has_value())
    r.fail("the phases (gas, particles) differ from the scene's effects");
  if (s.gas) {
    GasPhase& G = *s.gas;
    for (grid::Field* f : {&G.T, &G.eps, &G.eps_old, &G.H, &G.Tp, &G.Q}) r.get_vector(f->data(), f->size(), "a gas cell field");
    get_faces(r, G.beta, "the drag coefficients");
    get_faces(r, G.vp, "the particle velocity on faces");
    get_faces(r, G.source, "the momentum source");
    G.exchange_heat = r.get_bool();
    G.flow->restore(r);
  }
  if (s.particles) s.particles->dem->restore(r);
  const std::uint64_t n = s.particles ? s.particles->dem->particles().size() : 0;
  Exchange& X = s.x;
  r.get_vector_any(X.volume, "exchange volumes", n);
  r.get_vector_any(X.eps, "exchange porosities", n);
  r.get_vector_any(X.u, "exchange gas velocities", n);
  r.get_vector_any(X.f_press, "exchange pressure forces", n);
  r.get_vector_any(X.G_drag, "exchange drag", n);
  r.get_vector_any(X.K_drag, "exchange drag", n);
  r.get_vector_any(X.power, "exchange heat production", n);
  r.get_vector_any(X.G_heat, "exchange heat", n);
  r.get_vector_any(X.K_heat, "exchange heat", n);
  r.get_vector_any(X.heat_in, "exchange heat", n);
  X.heat_exchanged = r.get_bool();
  get_ledger(r, s.step);
  get_ledger(r, s.total);
  s.drag_scale = r.get<double>();
  initial_heat_ = r.get<double>();
  if (r.get<std::uint64_t>() != calls_.size()) r.fail("the call counts are for another set of effects");
  for (auto& [name, cs] : calls_) {
    if (r.get_string(256) != name) r.fail("the call counts are for another set of effects");
    for (long& v : cs) v = r.get<long>();
  }
  if (r.get<std::uint64_t>() != effects_.size()) r.fail("the effects differ from the scene's");
  for (auto& e : effects_) {
    const std::string name = r.get_string(256);
    if (name != e->name()) r.fail("effect '" + e->name() + "' expected, found '" + name + "'");
    e->restore(r);
  }
}

void Simulation::save_timing(BinaryWriter& w) const {
  w.tag("time");
  w.put<std::uint64_t>(seconds_.size());
  for (const auto& [name, t] : seconds_) {
    w.put_string(name);
    for (double v : t) w.put(v);
  }
}

void Simulation::restore_timing(BinaryReader& r) {
  r.tag("time");
  const auto k = r.get<std::uint64_t>();
  if (k > 1024) r.fail("timings of " + std::to_string(k) + " effects");
  for (std::uint64_t q = 0; q < k; ++q) {
    const std::string name = r.get_string(256);
    std::array<double, kStageCount> t{};
    for (double& v : t) v = r.get<double>();
    seconds_[name] = t;
  }
}

}  // namespace hotbed::sim
