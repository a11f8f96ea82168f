#pragma once
/// @file params_io.hpp
/// Physical parameters from and to TOML, and `--set KEY=VALUE` overrides.
/// Keys are the names in flatarm::kFields; values are numbers in SI units.

#include <string>
#include <string_view>
#include <vector>

#include "flatarm/model.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/status.hpp"

namespace CLI {
class App;
}

namespace flatarm::cli {

/// Where the parameters come from: Table 1, then the file (if any), then each --set in order.
struct ParamSource {
  std::string file;               ///< --params FILE (TOML); empty: Table 1 only
  std::vector<std::string> sets;  ///< --set KEY=VALUE, applied after the file
};

/// Adds --params FILE and --set KEY=VALUE (repeatable) to a (sub)command.
void add_param_options(CLI::App& app, ParamSource& source);

/// Overwrites the fields that `toml_text` names. `source_name` prefixes messages
/// ("FILE:LINE: ..."). Unknown keys, non-numbers, tables and TOML syntax errors (toml++ also
/// rejects duplicate keys) are errors. Returns false with a message; `p` may then be partly set.
bool load_toml(std::string_view toml_text, std::string_view source_name, ParameterSet<double>& p,
               std::string& error);

/// Reads `path` and calls load_toml.
bool load_toml_file(const std::string& path, ParameterSet<double>& p, std::string& error);

/// Applies one "KEY=VALUE" (VALUE a finite number).
bool apply_set(std::string_view assignment, ParameterSet<double>& p, std::string& error);

/// Table 1, then the file, then the --set list. Does not validate (see check_parameters).
bool load_parameters(const ParamSource& source, ParameterSet<double>& p, std::string& error);

/// Adds --plant-params FILE and --plant-set KEY=VALUE (repeatable): a simulated plant that
/// differs from the parameters the command otherwise uses.
void add_plant_options(CLI::App& app, ParamSource& plant);

/// The plant: `p` (the command's parameters), then plant.file, then each of plant.sets, then
/// checked. Messages name --plant-params, --plant-set or "plant".
bool load_plant_parameters(const ParamSource& plant, ParameterSet<double>& p, std::string& error);

/// The core's Status in words: "parameter Ks must be > 0 (got -1)" for a parameter (with
/// the value from `p`: Parameters or ParameterSet), the description of the derived quantity or other result
/// otherwise.
template <class T>
std::string explain(const Status& st, const T& p);

/// Empty when `p` is valid (validate() and the derived quantities of Model::make), else the
/// explanation of the core's Status.
template <class Scalar>
std::string check_parameters(const Parameters<Scalar>& p);
/// The same for a whole file's worth: the amplifier fields too.
std::string check_parameters(const ParameterSet<double>& p);

/// A TOML document holding every field of `p` with unit and description comments; load_toml
/// reads it back to the same bits.
std::string dump_toml(const ParameterSet<double>& p);

}  // namespace flatarm::cli
