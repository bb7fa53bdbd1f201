#pragma once
// What every example shares: the common flags, the output folder, OpenMP
// threads, probes/frames/progress while running, and run.json at the end.
// Exit codes: 0 done, 1 bad flags (CLI11), 2 invalid parameters, 3 the run
// stopped on a simulation error (run.json records it).

#include <CLI/CLI.hpp>

#include <chrono>
#include <csignal>
#include <sstream>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "mps/mps.hpp"

namespace app {

struct CommonOptions {
  std::string out{};
  double dx = 0;          // [m]
  double end_time = 0;    // [s]
  double c0 = 0;          // [m/s], 0: the case's default rule
  double vtu_every = 0;   // [s], 0: no frames
  double probe_every = 0; // [s], 0: the case's default
  int threads = 0;        // 0: OpenMP default
  double re_over_l0 = 3.1;
  double courant = 0.2;
  double beta = 0.97;
  double cs = 0.12;
  double viscosity = 1e-6;
  double alpha = 0.1;
  bool keep_negative_pressure = false;
  double checkpoint_every = 0;  // [s], 0: none
  std::string restart{};        // checkpoint file to resume from
};

/// Set by SIGINT / SIGTERM; the run stops cleanly after the current step.
inline volatile std::sig_atomic_t g_signal = 0;
extern "C" inline void on_signal(int s) { g_signal = s; }

/// Refuses a case whose particles would not fit in the memory available now.
inline void check_memory(double particles, const std::string& flag, double value) {
  // Measured resident memory: about 0.5 kB per particle at re = 3.1 l0
  // (fields, neighbour list with skin, workspace); 1 kB leaves room for output.
  constexpr double bytes_per_particle = 1024;
  double available = 0;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (meminfo >> key >> kb >> unit)
    if (key == "MemAvailable:") available = kb * 1024;
  const double need = particles * bytes_per_particle;
  if (available > 0 && need > available) {
    std::ostringstream m;
    m << flag << " = " << value << " would need about " << particles << " particles (~" << need / 1073741824.0
      << " GiB), more than the " << available / 1073741824.0 << " GiB of memory available; use a larger spacing";
    throw mps::InvalidArgument(m.str());
  }
}

/// Copies the common numerical flags into solver parameters.
template <int D>
void apply(const CommonOptions& o, mps::solver::Parameters<D>& p) {
  p.spacing = o.dx;
  p.re_over_l0 = o.re_over_l0;
  p.courant = o.courant;
  p.beta = o.beta;
  p.smagorinsky = o.cs;
  p.viscosity = o.viscosity;
  p.artificial_viscosity = o.alpha;
  p.clamp_negative_pressure = !o.keep_negative_pressure;
}

/// A number check with a readable message: "must be a number in (0, inf) m, got 'abc'".
inline CLI::Validator number(double lo, bool lo_open, const std::string& unit) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        const std::string range = std::string(lo_open ? "(" : "[") + CLI::detail::to_string(lo) + ", inf)" +
                                  (unit.empty() ? "" : " " + unit);
        double v = 0;
        std::size_t used = 0;
        try {
          v = std::stod(s, &used);
        } catch (...) {
          used = 0;
        }
        if (used != s.size() || s.empty() || !std::isfinite(v))
          return "must be a number in " + range + ", got '" + s + "'";
        if (lo_open ? !(v > lo) : !(v >= lo)) return "must be in " + range + ", got " + s;
        return {};
      },
      std::string(lo_open ? "> " : ">= ") + CLI::detail::to_string(lo));
}
inline CLI::Validator positive(const std::string& unit) { return number(0, true, unit); }
inline CLI::Validator non_negative(const std::string& unit) { return number(0, false, unit); }

inline void add_common_flags(CLI::App& cli, CommonOptions& o) {
  cli.add_option("--out", o.out, "output folder (created if missing)")->capture_default_str();
  cli.add_option("--dx", o.dx, "particle spacing l0 [m]")->check(positive("m"))->capture_default_str();
  cli.add_option("--end-time", o.end_time, "simulated time to reach [s]")
      ->check(positive("s"))
      ->capture_default_str();
  cli.add_option("--c0", o.c0, "artificial speed of sound [m/s] (0: 10 x the case's expected maximum speed)")
      ->check(non_negative("m/s"))
      ->capture_default_str();
  cli.add_option("--vtu-every", o.vtu_every, "interval between VTU frames [s] (0: no frames)")
      ->check(non_negative("s"))
      ->capture_default_str();
  cli.add_option("--probe-every", o.probe_every, "interval between probes.csv rows [s] (0: the case's default)")
      ->check(non_negative("s"))
      ->capture_default_str();
  cli.add_option("--re", o.re_over_l0, "kernel effective radius re / l0 [-]")->capture_default_str();
  cli.add_option("--courant", o.courant, "Courant number C in dt = C l0 / c0 [-], in (0, 1]")->capture_default_str();
  cli.add_option("--beta", o.beta, "free-surface threshold beta, n* < beta n0 [-], in (0, 1]")->capture_default_str();
  cli.add_option("--cs", o.cs, "Smagorinsky constant Cs of the SPS model [-]")->capture_default_str();
  cli.add_option("--viscosity", o.viscosity, "molecular kinematic viscosity [m^2/s]")->capture_default_str();
  cli.add_option("--alpha", o.alpha, "artificial viscosity alpha, nu_art = alpha c0 l0 / (2 (D + 2)) [-]")
      ->capture_default_str();
  cli.add_flag("--keep-negative-pressure", o.keep_negative_pressure,
               "keep fluid pressures below zero instead of clamping them to 0");
  cli.add_option("--checkpoint-every", o.checkpoint_every,
                 "interval between checkpoints [s] (0: none); checkpoint.mpsc and checkpoint.prev.mpsc in --out")
      ->check(non_negative("s"))
      ->capture_default_str();
  cli.add_option("--restart", o.restart, "resume from this checkpoint file (same case flags as the original run)")
      ->check(CLI::ExistingFile);
  cli.add_option("--threads", o.threads, "OpenMP threads (0: all available)")
      ->check(non_negative(""))
      ->capture_default_str();
}

/// Creates the output folder and proves it writable before any work starts.
inline std::filesystem::path prepare_output(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw mps::InvalidArgument("--out: cannot create output folder '" + out + "': " + ec.message());
  const fs::path probe = fs::path(out) / ".mps_write_test";
  {
    std::ofstream f(probe);
    if (!f) throw mps::InvalidArgument("--out: output folder '" + out + "' is not writable");
  }
  fs::remove(probe, ec);
  return out;
}

inline int set_threads(int threads) {
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
#else
  if (threads > 1) std::cerr << "warning: built without OpenMP; --threads " << threads << " ignored\n";
  return 1;
#endif
}

inline mps::io::JsonObject openmp_record(int threads) {
  mps::io::JsonObject o;
#ifdef _OPENMP
  o.set("enabled", true).set("version", long(_OPENMP)).set("threads", threads);
#else
  o.set("enabled", false).set("threads", 1);
#endif
  return o;
}

template <int D, class S>
mps::io::JsonObject parameters_record(const mps::solver::Parameters<D, S>& p) {
  mps::io::JsonObject o;
  auto vec = [](const mps::Vec<D, S>& v) { return std::vector<double>(v.data(), v.data() + D); };
  o.set("spacing_m", double(p.spacing))
      .set("re_over_l0", double(p.re_over_l0))
      .set("effective_radius_m", double(p.effective_radius()))
      .set("density_kg_m3", double(p.density))
      .set("sound_speed_m_s", double(p.sound_speed))
      .set("expected_max_speed_m_s", double(p.expected_max_speed))
      .set("courant", double(p.courant))
      .set("beta", double(p.beta))
      .set("viscosity_m2_s", double(p.viscosity))
      .set("smagorinsky_cs", double(p.smagorinsky))
      .set("artificial_viscosity_alpha", double(p.artificial_viscosity))
      .set("artificial_viscosity_m2_s", double(p.artificial_kinematic_viscosity()))
      .set("gravity_m_s2", vec(p.gravity))
      .set("domain_lo_m", vec(p.domain_lo))
      .set("domain_hi_m", vec(p.domain_hi))
      .set("skin_over_l0", double(p.skin_over_l0))
      .set("clamp_negative_pressure", p.clamp_negative_pressure);
  return o;
}

/// Parameters and particles of a case built on a DamBreak description: c0 by
/// the 10 u_max rule unless --c0 is given, domain and fluid region from the
/// tank, the geometry validated and the memory estimate checked before any
/// particle is allocated.
struct PreparedCase {
  mps::solver::Parameters<2> params;
  mps::Particles<2> particles;
};

inline PreparedCase prepare_case(const CommonOptions& o, const mps::geometry::DamBreak<double>& dam) {
  PreparedCase c;
  auto& prm = c.params;
  apply(o, prm);
  prm.expected_max_speed = dam.expected_max_speed();
  prm.sound_speed = o.c0 > 0 ? o.c0 : 10 * prm.expected_max_speed;
  const int dummies = mps::boundary::WallAndDummy::dummy_layers(prm.re_over_l0 * o.dx, o.dx);
  std::tie(prm.domain_lo, prm.domain_hi) = dam.domain(o.dx, dummies);
  std::tie(prm.fluid_lo, prm.fluid_hi) = dam.fluid_region(o.dx);
  dam.validate(o.dx);
  check_memory(dam.estimated_particles(o.dx, dummies), "--dx", o.dx);
  c.particles = dam.build(o.dx, dummies);
  return c;
}

/// Runs a composed solver to o.end_time with probes, frames and progress, then
/// writes run.json. `probe` returns one row matching `columns` (first t_s).
template <class Sim>
int run(const std::string& case_name, const CommonOptions& o, Sim& sim, const std::vector<std::string>& columns,
        const std::function<std::vector<double>(const Sim&)>& probe, double probe_every,
        mps::io::JsonObject case_record, int threads) {
  namespace fs = std::filesystem;
  const fs::path out = o.out;
  const auto& P = sim.particles();
  mps::io::JsonObject record;
  record.set("case", case_name)
      .set("mps_version", mps::version_string)
      .set("case_parameters", case_record)
      .set("parameters", parameters_record(sim.parameters()))
      .set("kernel", std::string(Sim::model_type::kernel::name))
      .set("eos", std::string(Sim::model_type::eos::name))
      .set("turbulence", std::string(Sim::model_type::turbulence::name))
      .set("n0", double(sim.reference().n0))
      .set("lambda_m2", double(sim.reference().lambda))
      .set("particles", mps::io::JsonObject()
                            .set("fluid", P.count(mps::Kind::Fluid))
                            .set("wall", P.count(mps::Kind::Wall))
                            .set("dummy", P.count(mps::Kind::Dummy))
                            .set("total", P.size()))
      .set("openmp", openmp_record(threads))
      .set("warnings", sim.warnings());

  if (!o.restart.empty()) {
    sim.restore(o.restart);
    std::fprintf(stderr, "%s: resumed from %s at t = %.6g s, step %ld\n", case_name.c_str(), o.restart.c_str(),
                 double(sim.time()), sim.steps());
    if (!(o.end_time > sim.time())) {
      std::ostringstream m;
      m << "--end-time = " << o.end_time << " s is not after the restart time " << sim.time() << " s";
      throw mps::InvalidArgument(m.str());
    }
  }
  const double resume = o.restart.empty() ? -1.0 : double(sim.time());
  record.set("restarted_from", o.restart).set("restart_time_s", resume);
  mps::io::CsvWriter csv(out / "probes.csv", columns, resume);
  std::unique_ptr<mps::io::VtuSeries> frames;
  auto frame = [&](const Sim& s) {
    if (!frames) frames = std::make_unique<mps::io::VtuSeries>(out, "frames", resume);
    frames->write(s.particles(), s.reference().n0, double(s.time()));
  };
  if (o.vtu_every > 0) sim.every(o.vtu_every, frame);
  sim.every(probe_every, [&](const Sim& s) { csv.row(probe(s)); });
  auto checkpoint = [&](const Sim& s) {
    // Keep the last two: write the new one beside, then rotate.
    namespace fs = std::filesystem;
    s.save_checkpoint(out / "checkpoint.next.mpsc");
    if (fs::exists(out / "checkpoint.mpsc")) fs::rename(out / "checkpoint.mpsc", out / "checkpoint.prev.mpsc");
    fs::rename(out / "checkpoint.next.mpsc", out / "checkpoint.mpsc");
  };
  if (o.checkpoint_every > 0) sim.every(o.checkpoint_every, checkpoint);
  mps::io::Progress progress(o.end_time);
  g_signal = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  sim.every(0, [&](const Sim& s) {
    if (g_signal) throw mps::Interrupted("interrupted by signal " + std::to_string(int(g_signal)));
    progress.update(s.time(), s.steps(), s.dt(), s.particles().size());
  });

  int rc = 0;
  std::string status = "completed";
  try {
    sim.run_until(o.end_time);
  } catch (const mps::SimulationError& e) {
    std::cerr << "error: simulation stopped: " << e.what() << '\n';
    status = std::string("stopped: ") + e.what();
    rc = 3;
    frame(sim);
  } catch (const mps::Interrupted& e) {
    const int sig = int(g_signal);
    std::cerr << "mps: " << e.what() << " at t = " << sim.time() << " s, step " << sim.steps()
              << "; writing checkpoint.mpsc and a last frame\n";
    checkpoint(sim);
    frame(sim);
    status = std::string(e.what()) + "; resume with --restart " + (out / "checkpoint.mpsc").string();
    rc = 128 + sig;
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  progress.update(sim.time(), sim.steps(), sim.dt(), sim.particles().size(), true);
  csv.close();
  const std::size_t fluid_now = sim.particles().count(mps::Kind::Fluid);
  record.set("status", status)
      .set("simulated_time_s", double(sim.time()))
      .set("steps", sim.steps())
      .set("last_dt_s", double(sim.dt()))
      .set("wall_time_s", sim.wall_seconds())
      .set("particle_steps_per_s", sim.particle_steps_per_second())
      .set("neighbour_list_builds", sim.state().list_builds)
      .set("fluid_particles_conserved", fluid_now == sim.initial_fluid_count())
      .set("probe_rows", csv.rows())
      .set("vtu_frames", frames ? frames->frames() : std::size_t{0});
  mps::io::write_json(out / "run.json", record);
  std::fprintf(stderr, "%s: %s after %ld steps, %.1f s wall, %.2f M particle-steps/s; output in %s\n",
               case_name.c_str(), status.c_str(), sim.steps(), sim.wall_seconds(),
               sim.particle_steps_per_second() * 1e-6, out.string().c_str());
  return rc;
}

/// main() body: parse flags, then run `body`; maps errors to exit codes.
inline int guarded_main(CLI::App& cli, int argc, char** argv, const std::function<int()>& body) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  try {
    return body();
  } catch (const mps::InvalidArgument& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 4;
  }
}

}  // namespace app
