#include "params_io.hpp"

#include <CLI/CLI.hpp>
#include <toml++/toml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "csv.hpp"
#include "number.hpp"
#include "output_file.hpp"
#include "text_file.hpp"

namespace flatarm::cli {

namespace {

std::string known_keys() {
  std::string s;
  for (const auto& info : kFields) {
    if (!s.empty()) s += ", ";
    s += info.name;
  }
  return s;
}

std::string where(std::string_view source_name, const toml::source_region& region) {
  std::ostringstream os;
  os << source_name << ':' << region.begin.line << ": ";
  return os.str();
}

/// A double as a TOML float: shortest round-trip digits, with ".0" when they look like an integer.
std::string toml_float(double v) {
  std::string s = format_number(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf, nan
  return s;
}

}  // namespace

void add_param_options(CLI::App& app, ParamSource& source) {
  app.add_option("--params", source.file, "TOML file of parameters (see `flatarm params`)")
      ->type_name("FILE")
      ->check(non_empty_path());
  app.add_option("--set", source.sets, "override one parameter, after --params (repeatable)")
      ->type_name("KEY=VALUE")
      ->take_all()
      ->allow_extra_args(false);
}

void add_plant_options(CLI::App& app, ParamSource& plant) {
  app.add_option("--plant-params", plant.file, "plant parameters (TOML) over the planner's")
      ->type_name("FILE");
  app.add_option("--plant-set", plant.sets, "override one plant parameter (repeatable), after --plant-params")
      ->type_name("KEY=VALUE");
}

bool load_plant_parameters(const ParamSource& plant, ParameterSet<double>& p, std::string& error) {
  if (!plant.file.empty() && !load_toml_file(plant.file, p, error)) {
    error = "--plant-params: " + error;
    return false;
  }
  for (const std::string& s : plant.sets)
    if (!apply_set(s, p, error)) {
      error.insert(0, "--plant-set: ");
      return false;
    }
  if (std::string why = check_parameters(p); !why.empty()) {
    error = "plant " + why;
    return false;
  }
  return true;
}

bool load_toml(std::string_view toml_text, std::string_view source_name, ParameterSet<double>& p,
               std::string& error) {
  toml::table table;
  try {
    table = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    error = where(source_name, e.source()) + "invalid TOML: " + std::string(e.description());
    return false;
  }
  for (const auto& [key, node] : table) {
    const Field field = field_from_name(key.str());
    if (field == Field::none) {
      error = where(source_name, key.source()) + "unknown parameter '" + std::string(key.str()) +
              "' (known: " + known_keys() + ")";
      return false;
    }
    double value = 0;
    if (const auto* f = node.as_floating_point()) {
      value = f->get();
    } else if (const auto* i = node.as_integer()) {
      value = static_cast<double>(i->get());
    } else {
      error = where(source_name, node.source()) + "parameter " + std::string(key.str()) + " must be a number";
      return false;
    }
    field_ref(p, field) = value;
  }
  return true;
}

bool load_toml_file(const std::string& path, ParameterSet<double>& p, std::string& error) {
  // A parameter file is a few hundred bytes; the cap keeps /dev/zero and the like finite.
  constexpr std::streamsize kMaxBytes = 1 << 20;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "--params: cannot read '" + path + "': " + std::strerror(errno);
    return false;
  }
  std::string text(static_cast<std::size_t>(kMaxBytes) + 1, '\0');
  in.read(text.data(), kMaxBytes + 1);
  if (in.bad()) {
    error = "--params: cannot read '" + path + "': " + std::strerror(errno);
    return false;
  }
  if (in.gcount() > kMaxBytes) {
    error = "--params: '" + path + "' is larger than 1 MiB";
    return false;
  }
  text.resize(static_cast<std::size_t>(in.gcount()));
  return load_toml(text, path, p, error);
}

bool apply_set(std::string_view assignment, ParameterSet<double>& p, std::string& error) {
  const auto eq = assignment.find('=');
  const std::string shown = shown_text(assignment);  // capped and escaped: argv can be huge
  if (eq == std::string_view::npos) {
    error = "--set '" + shown + "': expected KEY=VALUE";
    return false;
  }
  const std::string_view key = assignment.substr(0, eq);
  const Field field = field_from_name(key);
  if (field == Field::none) {
    error =
        "--set '" + shown + "': unknown parameter '" + shown_text(key) + "' (known: " + known_keys() + ")";
    return false;
  }
  double value = 0;
  if (!parse_finite(assignment.substr(eq + 1), value)) {
    error = "--set '" + shown + "': '" + shown_text(assignment.substr(eq + 1)) + "' " +
            number_problem(assignment.substr(eq + 1));
    return false;
  }
  field_ref(p, field) = value;
  return true;
}

bool load_parameters(const ParamSource& source, ParameterSet<double>& p, std::string& error) {
  p = ParameterSet<double>{};
  if (!source.file.empty() && !load_toml_file(source.file, p, error)) return false;
  for (const auto& s : source.sets)
    if (!apply_set(s, p, error)) return false;
  return true;
}

template <class T>
std::string explain(const Status& st, const T& p) {
  if (is_parameter_error(st.result))
    return std::string("parameter ") + field_name(st.field) + " " + describe(st.result) + " (got " +
           format_number(field_value(p, st.field)) + ")";
  if (is_range_error(st.result)) return std::string("the parameters are valid, but ") + describe(st.result);
  return describe(st.result);
}

template <class Scalar>
std::string check_parameters(const Parameters<Scalar>& p) {
  Model<Scalar> md{};
  const Status st = Model<Scalar>::make(p, md);
  return st.ok() ? std::string() : explain(st, p);
}

std::string check_parameters(const ParameterSet<double>& p) {
  if (std::string bad = check_parameters(p.arm); !bad.empty()) return bad;
  const Status st = validate(p.amplifier);
  return st.ok() ? std::string() : explain(st, p);
}

template std::string explain(const Status&, const ParameterSet<double>&);
template std::string explain(const Status&, const Parameters<double>&);
template std::string explain(const Status&, const Parameters<float>&);
template std::string check_parameters(const Parameters<double>&);
template std::string check_parameters(const Parameters<float>&);

std::string dump_toml(const ParameterSet<double>& p) {
  std::string s =
      "# flatarm physical parameters, SI units. The defaults are Table 1 of Markus, \"Flatness\n"
      "# based Feed-forward Control of a Flexible Robot Arm under Gravity and Joint Friction\".\n"
      "# Use with: flatarm plan --params FILE [--set KEY=VALUE ...]. Unknown keys are errors.\n";
  for (const auto& info : kFields) {
    s += "\n# ";
    s += info.description;
    s += " [";
    s += info.unit;
    s += "]";
    if (info.rule != Rule::Finite) {
      s += ", ";
      s += describe(info.rule);
    }
    s += "\n";
    s += info.name;
    s += " = ";
    s += toml_float(field_value(p, info.field));
    s += "\n";
  }
  return s;
}

}  // namespace flatarm::cli
