#pragma once
// Command-line flags for a simulation program, made from the same description
// as everything else (needs CLI11; the rest of mps does not):
//
//   CLI::App cli("my_case: ...");
//   mps::Parameters<Model> prm;  prm.spacing = 0.01;   // the case's defaults
//   mps::harness::RunOptions o{.out = "out/my_case", .end_time = 1.0};
//   mps::harness::add_run_flags(cli, o);
//   mps::harness::add_parameter_flags(cli, prm);       // one flag per described parameter
//   return mps::harness::main(cli, argc, argv, [&] { ...; return run.execute(); });
//
// A flag's value is checked against its parameter's range when it is parsed:
// "--beta: must be in (0, 1], got 1.5". Exit codes: see mps/harness/run.hpp.
//
// Case files: `--config case.toml` reads the same options from a TOML file
// (CLI11's config support; keys are the flag names without "--", e.g.
// `dx = 0.01`, `end-time = 2`); flags given on the command line override the
// file. An unknown key, a wrong type, a value out of range or a missing file is
// refused before anything is written, naming the key and the file, with the
// exit code of a bad flag. Every run writes its complete effective
// configuration to OUT/config.toml (every option, defaults included, in full
// precision), so `--config OUT/config.toml --out OTHER` repeats the run
// bit-identically.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

#include "mps/core/error.hpp"
#include "mps/core/parameter.hpp"
#include "mps/harness/run.hpp"

namespace mps::harness {

/// A CLI11 check that the text is a number the spec admits, with a message
/// naming the range and the unit: "must be a number in (0, inf) m, got 'abc'".
inline CLI::Validator in_range(const Spec& spec, bool integer = false) {
  const std::string range = spec.range() + (spec.unit == "-" ? "" : " " + std::string(spec.unit));
  return CLI::Validator(
      [spec, range, integer](std::string& s) -> std::string {
        double v = 0;
        std::size_t used = 0;
        try {
          v = std::stod(s, &used);
        } catch (...) {
          used = 0;
        }
        if (used != s.size() || s.empty() || !std::isfinite(v) || (integer && v != std::floor(v)))
          return std::string("must be ") + (integer ? "an integer" : "a number") + " in " + range + ", got '" + s + "'";
        if (!spec.admits(v)) return "must be in " + range + ", got " + s;
        return {};
      },
      range);
}

using mps::exact;

/// A positive length, time, speed... with its unit.
inline CLI::Validator positive(std::string_view unit) { return in_range(Spec{.unit = unit, .lo = 0, .lo_open = true}); }
/// A non-negative one.
inline CLI::Validator non_negative(std::string_view unit) { return in_range(Spec{.unit = unit, .lo = 0}); }

/// --out, --end-time, --vtu-every, --probe-every, --checkpoint-every, --restart, --threads.
/// --config, --out, --end-time, --vtu-every, --probe-every,
/// --checkpoint-every, --restart, --threads.
inline void add_run_flags(CLI::App& cli, RunOptions& o) {
  cli.set_config("--config", "", "read the options from a TOML case file; flags on the command line override it");
  cli.allow_config_extras(false);
  cli.add_option("--out", o.out, "output folder (created if missing)")->capture_default_str();
  cli.add_option("--end-time", o.end_time, "simulated time to reach [s]")
      ->check(positive("s"))
      ->default_str(exact(o.end_time));
  cli.add_option("--vtu-every", o.frame_every, "interval between VTU frames [s] (0: no frames)")
      ->check(non_negative("s"))
      ->default_str(exact(o.frame_every));
  cli.add_option("--probe-every", o.probe_every, "interval between probes.csv rows [s] (0: the case's default)")
      ->check(non_negative("s"))
      ->default_str(exact(o.probe_every));
  cli.add_option("--checkpoint-every", o.checkpoint_every,
                 "interval between checkpoints [s] (0: none); checkpoint.mpsc and checkpoint.prev.mpsc in --out")
      ->check(non_negative("s"))
      ->default_str(exact(o.checkpoint_every));
  cli.add_option("--restart", o.restart,
                 "resume from this checkpoint file (same case flags as the original run); if it is missing or "
                 "damaged, the folder's checkpoint.next.mpsc or checkpoint.prev.mpsc is used, with a message");
  cli.add_option("--threads", o.threads, "OpenMP threads (0: all available)")
      ->check(in_range(Spec{.lo = 0}, true))
      ->capture_default_str();
}

/// One flag per described parameter that has a flag name, bound to the
/// parameter itself (its current value is the default shown by --help).
/// With `skip_existing`, flags the program already has are left alone (the
/// parameters of a second model that shares them; see copy_shared).
template <class Params>
void add_parameter_flags(CLI::App& cli, Params& p, bool skip_existing = false) {
  p.for_each_part([&](std::string_view slot, std::string_view, auto& part) {
    for_each_field(part, [&](const Spec& s, auto& value) {
      if (s.flag.empty()) return;
      if (skip_existing && cli.get_option_no_throw("--" + std::string(s.flag)) != nullptr) return;
      using T = std::remove_cvref_t<decltype(value)>;
      std::string help(s.label);
      if (s.unit != "-") help += " [" + std::string(s.unit) + "]";
      if (!s.note.empty()) help += "; " + std::string(s.note);
      if (slot != "case") help += " (" + std::string(slot) + ")";
      const std::string flag = "--" + std::string(s.flag);
      if constexpr (std::is_same_v<T, bool>) {
        // The default recorded too: config.toml writes a flag without one as
        // false, which would switch off, on repeating the run, a flag that is
        // on by default.
        cli.add_flag(flag, value, help)->default_str(exact(value));
      } else {
        cli.add_option(flag, value, help + ", in " + s.range())
            ->check(in_range(s, std::is_integral_v<T>))
            ->default_str(exact(value));
      }
    });
  });
}

namespace detail {
/// "slot.key" of every described field whose defaults differ between the
/// parameters types A and B (NaN and NaN: both unset, the same).
template <class A, class B>
std::vector<std::string> differing_defaults() {
  auto differ = [](const auto& a, const auto& b) { return !(a == b || (a != a && b != b)); };
  std::vector<std::string> differing;
  B base{};
  copy_shared_fields(A{}, base, [&](std::string_view slot, const Spec& s, const auto& theirs, const auto& ours) {
    if (differ(theirs, ours)) differing.push_back(std::string(slot) + "." + std::string(s.key));
    return false;
  });
  return differing;
}

/// The effective configuration as TOML: every option, defaults included. An
/// option not given that has no default (CLI11 writes key="", which it reads
/// back as one empty value and refuses, e.g. a repeatable option with no
/// value) becomes the comment not_given_line(key).
inline std::string config_text(const CLI::App& cli) {
  std::string text = cli.config_to_str(true, true);
  for (const CLI::Option* opt : cli.get_options()) {
    if (opt->count() > 0 || opt->get_lnames().empty()) continue;
    const std::string& key = opt->get_lnames().front();
    const std::string line = "\n" + key + "=\"\"\n";
    if (const auto at = text.find(line); at != std::string::npos)
      text.replace(at, line.size(), "\n" + not_given_line(key) + "\n");
  }
  return text;
}

inline bool listed(const std::vector<std::string>& keys, std::string_view slot, const Spec& s) {
  return std::find(keys.begin(), keys.end(), std::string(slot) + "." + std::string(s.key)) != keys.end();
}

/// Whether the field's flag was given (on the command line or in the case file).
inline bool given(const CLI::App& cli, const Spec& s) {
  if (s.flag.empty()) return false;
  const auto* opt = cli.get_option_no_throw("--" + std::string(s.flag));
  return opt != nullptr && opt->count() > 0;
}
}  // namespace detail

/// Appends to the help of every flag bound to `bound` whose default differs in
/// `other` (another model's parameters) the default it takes there,
/// "(default V with LABEL)": e.g. the artificial viscosity, the corrected
/// gradient and the shifting that a scheme recommends (adopt_defaults applies them).
template <class Bound, class Other>
void note_other_defaults(CLI::App& cli, const Bound&, const Other& other, std::string_view label) {
  const auto differing = detail::differing_defaults<Bound, Other>();
  Bound scratch{};
  copy_shared_fields(other, scratch, [&](std::string_view slot, const Spec& s, const auto& theirs, const auto&) {
    if (!detail::listed(differing, slot, s)) return false;
    if (auto* opt = cli.get_option_no_throw("--" + std::string(s.flag)); opt != nullptr)
      opt->description(opt->get_description() + " (default " + exact(theirs) + " with " + std::string(label) + ")");
    return false;
  });
}

/// After parsing, for a run of another model than the one whose parameters
/// the flags write to (`bound`): every flag that was not given (on the command
/// line or in the case file) takes the other model's default where the two
/// differ, e.g. the lower artificial viscosity a diffusive scheme recommends.
/// The option's default is updated too, so config.toml records what runs.
/// Call from a parse-complete callback (before harness::main saves config.toml).
template <class Bound, class Other>
void adopt_defaults(CLI::App& cli, Bound& bound, const Other& defaults) {
  const auto differing = detail::differing_defaults<Bound, Other>();
  copy_shared_fields(defaults, bound, [&](std::string_view slot, const Spec& s, const auto& theirs, const auto&) {
    if (!detail::listed(differing, slot, s) || detail::given(cli, s)) return false;
    auto* opt = cli.get_option_no_throw("--" + std::string(s.flag));
    if (opt == nullptr) return false;
    opt->default_str(exact(theirs));
    return true;
  });
}

/// The settings the flags wrote to `from` (a model's parameters) copied onto
/// `to`, a model of another dimension or scalar type: every shared field,
/// except where the two models' defaults differ and the flag was not given,
/// where `to` keeps its own default (e.g. the 3D collision distance). Those
/// options' defaults become `to`'s; call retake_config after the last copy so
/// that config.toml records what runs.
template <class From, class To>
void copy_settings(CLI::App& cli, const From& from, To& to) {
  const auto differing = detail::differing_defaults<From, To>();
  copy_shared_fields(from, to, [&](std::string_view slot, const Spec& s, const auto&, const auto& own) {
    if (!detail::listed(differing, slot, s) || detail::given(cli, s)) return true;
    if (auto* opt = cli.get_option_no_throw("--" + std::string(s.flag)); opt != nullptr) opt->default_str(exact(own));
    return false;
  });
}

/// The effective configuration that harness::main recorded after parsing,
/// taken again after options' defaults changed (copy_settings).
inline void retake_config(const CLI::App& cli) {
  if (!detail::effective_config().empty()) detail::effective_config() = detail::config_text(cli);
}

/// main() body: parses the flags, runs `body`, and maps errors to exit codes
/// (1xx bad flags, 2 invalid input, 3 simulation error, 4 I/O or other).
inline int main(CLI::App& cli, int argc, char** argv, const std::function<int()>& body) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    const auto* config = cli.get_config_ptr();
    const bool from_file = config && config->count() > 0;
    std::string what = e.what();
    const std::string extra = "INI was not able to parse ";
    if (what.rfind(extra, 0) == 0) what = "unknown key '" + what.substr(extra.size()) + "'";
    std::cerr << "error: " << what;
    if (from_file) std::cerr << " (options read from the case file " << config->as<std::string>() << ")";
    std::cerr << "\nRun with --help for the options and their ranges.\n";
    return e.get_exit_code();
  }
  detail::effective_config() = detail::config_text(cli);
  try {
    return body();
  } catch (const InvalidArgument& e) {
    std::cerr << "error: " << e.what() << '\n';
    return exit_code::invalid;
  } catch (const SimulationError& e) {
    std::cerr << "error: simulation stopped: " << e.what() << '\n';
    return exit_code::simulation_error;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return exit_code::io_error;
  }
}

}  // namespace mps::harness
