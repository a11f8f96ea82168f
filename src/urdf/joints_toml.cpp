// The joints TOML ([joints.NAME] tables of drive constants), JOINT.KEY=VALUE overrides and the
// validation of a whole robot.
#include <toml++/toml.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "flatarm/chain/model.hpp"
#include "urdf_robot.hpp"

namespace flatarm::urdf {

namespace {

std::string drive_keys() {
  std::string s;
  for (const Field f : chain::kDriveFields) {
    if (!s.empty()) s += ", ";
    s += field_name(f);
  }
  return s;
}

std::string joint_names(const Robot& robot) {
  std::string s;
  for (const ChainJoint& j : robot.joints) {
    if (!s.empty()) s += ", ";
    s += j.name;
  }
  return s;
}

Field drive_key(std::string_view key) {
  for (const Field f : chain::kDriveFields)
    if (key == field_name(f)) return f;
  return Field::none;
}

std::string where(std::string_view source, const toml::source_region& region) {
  std::ostringstream os;
  os << source << ':' << region.begin.line << ": ";
  return os.str();
}

double& value_ref(ChainJoint& j, Field f) { return *chain::drive_field(j.drive, j.amplifier, f); }

bool parse_number(std::string_view text, double& out) {
  // As the single link's --set: a leading '+' is allowed, nothing else around the number.
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return false;
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
    return false;
  out = v;
  return true;
}

const char* rule_text(Result e) { return describe(e); }

std::string number_text(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

bool load_joints_toml(std::string_view text, std::string_view source, Robot& robot, std::string& error) {
  toml::table doc;
  try {
    doc = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    error = where(source, e.source()) + "invalid TOML: " + std::string(e.description());
    return false;
  }
  Robot r = robot;
  std::vector<std::vector<bool>> seen(r.joints.size(), std::vector<bool>(chain::kDriveFields.size(), false));
  for (const auto& [key, node] : doc) {
    if (key.str() != "joints") {
      error = where(source, key.source()) + "unknown key '" + std::string(key.str()) +
              "' (expected [joints.NAME] tables)";
      return false;
    }
    const toml::table* joints = node.as_table();
    if (joints == nullptr) {
      error = where(source, node.source()) + "'joints' must be a table of [joints.NAME] tables";
      return false;
    }
    for (const auto& [jname, jnode] : *joints) {
      const int j = r.find(jname.str());
      if (j < 0) {
        error = where(source, jname.source()) + "unknown joint '" + std::string(jname.str()) +
                "' (the chain's joints: " + joint_names(r) + ")";
        return false;
      }
      const toml::table* table = jnode.as_table();
      if (table == nullptr) {
        error = where(source, jnode.source()) + "joints." + std::string(jname.str()) + " must be a table";
        return false;
      }
      for (const auto& [k, v] : *table) {
        const Field f = drive_key(k.str());
        if (f == Field::none) {
          error = where(source, k.source()) + "joint '" + std::string(jname.str()) + "': unknown key '" +
                  std::string(k.str()) + "' (known: " + drive_keys() + ")";
          return false;
        }
        double value = 0;
        if (const auto* fp = v.as_floating_point()) {
          value = fp->get();
        } else if (const auto* ip = v.as_integer()) {
          value = static_cast<double>(ip->get());
        } else {
          error = where(source, v.source()) + "joint '" + std::string(jname.str()) +
                  "': " + std::string(k.str()) + " must be a number";
          return false;
        }
        value_ref(r.joints[static_cast<std::size_t>(j)], f) = value;
        for (std::size_t i = 0; i < chain::kDriveFields.size(); ++i)
          if (chain::kDriveFields[i] == f) seen[static_cast<std::size_t>(j)][i] = true;
      }
    }
  }
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    std::string missing;
    for (std::size_t i = 0; i < chain::kDriveFields.size(); ++i) {
      if (seen[j][i]) continue;
      if (!missing.empty()) missing += ", ";
      missing += field_name(chain::kDriveFields[i]);
    }
    if (!missing.empty()) {
      error = std::string(source) + ": joint '" + r.joints[j].name + "' is missing " + missing +
              " (a [joints." + r.joints[j].name + "] table needs " + drive_keys() + ")";
      return false;
    }
  }
  robot = std::move(r);
  return true;
}

bool load_joints_file(const std::string& path, Robot& robot, std::string& error) {
  constexpr std::streamsize kMaxBytes = 1 << 20;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "--joints: cannot read '" + path + "': " + std::strerror(errno);
    return false;
  }
  std::string text(static_cast<std::size_t>(kMaxBytes) + 1, '\0');
  in.read(text.data(), kMaxBytes + 1);
  if (in.bad()) {
    error = "--joints: cannot read '" + path + "': " + std::strerror(errno);
    return false;
  }
  if (in.gcount() > kMaxBytes) {
    error = "--joints: '" + path + "' is larger than 1 MiB";
    return false;
  }
  text.resize(static_cast<std::size_t>(in.gcount()));
  return load_joints_toml(text, path, robot, error);
}

bool apply_joint_set(std::string_view assignment, Robot& robot, std::string& error) {
  const std::string shown(assignment);
  const auto eq = assignment.find('=');
  const std::string_view lhs = assignment.substr(0, eq);
  const auto dot = lhs.rfind('.');
  if (eq == std::string_view::npos || dot == std::string_view::npos) {
    error = "--set '" + shown + "': expected JOINT.KEY=VALUE";
    return false;
  }
  const std::string_view jname = lhs.substr(0, dot), key = lhs.substr(dot + 1);
  const int j = robot.find(jname);
  if (j < 0) {
    error = "--set '" + shown + "': unknown joint '" + std::string(jname) +
            "' (the chain's joints: " + joint_names(robot) + ")";
    return false;
  }
  const Field f = drive_key(key);
  if (f == Field::none) {
    error = "--set '" + shown + "': unknown key '" + std::string(key) + "' (known: " + drive_keys() + ")";
    return false;
  }
  double value = 0;
  if (!parse_number(assignment.substr(eq + 1), value)) {
    error = "--set '" + shown + "': '" + std::string(assignment.substr(eq + 1)) + "' is not a finite number";
    return false;
  }
  value_ref(robot.joints[static_cast<std::size_t>(j)], f) = value;
  return true;
}

std::string check_robot(const Robot& robot, bool as_float) {
  if (robot.joints.empty() || robot.size() > kMaxJoints)
    return "the chain has " + std::to_string(robot.size()) + " joints; 1 to " + std::to_string(kMaxJoints) +
           " are supported";
  for (const ChainJoint& j : robot.joints) {
    ChainJoint copy = j;
    for (const Field f : chain::kDriveFields) {
      const double v = value_ref(copy, f);
      const Result e = as_float
                           ? check_value(kFields[static_cast<std::size_t>(f)].rule, static_cast<float>(v))
                           : check_value(kFields[static_cast<std::size_t>(f)].rule, v);
      if (e != Result::Ok)
        return "joint '" + j.name + "': " + field_name(f) + " " + rule_text(e) + " (got " + number_text(v) +
               ")" + (as_float ? " when rounded to float" : "");
    }
  }
  // The geometry: what chain::validate checks beyond the drives, with the joint named.
  return with_joint_count(robot.size(), [&](auto n) -> std::string {
    constexpr int N = decltype(n)::value;
    const chain::ChainDescription<double, N> d = description<N>(robot);
    const Status st = as_float ? chain::validate(chain::cast<float>(d)) : chain::validate(d);
    if (st.ok()) return {};
    if (st.joint < 0) return std::string(describe(st.result)) + (as_float ? " in float" : "");
    return "joint '" + robot.joints[static_cast<std::size_t>(st.joint)].name + "': " + describe(st.result) +
           (as_float ? " in float" : "");
  });
}

}  // namespace flatarm::urdf
