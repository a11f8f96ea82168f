// Prints the mismatch grid of the tracking controller (the table of docs/tracking.md):
//   tracking_grid [counts] [move...]
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "tracking_run.hpp"

using namespace flatarm;
using namespace flatarm::test;

int main(int argc, char** argv) {
  TrackSetup su;
  if (argc > 1) su.counts = static_cast<std::uint32_t>(std::atoi(argv[1]));
  if (const char* p = std::getenv("POLE"))
    for (double& x : su.design.poles) x = std::atof(p);
  if (const char* p = std::getenv("POLES"))
    for (std::size_t i = 0; i < 5; ++i)
      su.design.poles[i] = std::strtod(i == 0                ? p
                                       : std::strchr(p, ',') ? (p = std::strchr(p, ',') + 1)
                                                             : p,
                                       nullptr);
  if (const char* p = std::getenv("DNOISE")) su.design.disturbance_noise = std::atof(p);
  if (const char* p = std::getenv("DZ")) su.design.deadzone = std::atof(p);
  if (const char* p = std::getenv("DCOUNTS")) su.design.counts_per_rev = std::atof(p);
  if (const char* p = std::getenv("MNOISE")) su.design.motor_noise = std::atof(p);
  if (const char* p = std::getenv("LNOISE")) su.design.link_noise = std::atof(p);
  if (const char* p = std::getenv("OPEN")) su.closed = std::atoi(p) == 0;
  if (const char* p = std::getenv("RULE")) su.rule = static_cast<HoldRule>(std::atoi(p));
  if (const char* p = std::getenv("NOISE")) su.noise = std::atof(p);
  if (const char* p = std::getenv("SETTLE_DEADBAND")) su.design.settle_deadband = std::atof(p);
  if (const char* p = std::getenv("SETTLE_CORRECTIONS")) su.design.settle_corrections = std::atoi(p);
  if (const char* p = std::getenv("SETTLE_START")) su.design.settle_start = std::atof(p);
  if (const char* p = std::getenv("SETTLE_RAMP")) su.design.settle_ramp = std::atof(p);
  if (const char* p = std::getenv("SETTLE_LOOP")) su.design.settle_loop = std::atof(p);
  if (const char* p = std::getenv("SETTLE_PRELOAD")) su.design.settle_preload = std::atof(p);
  const Parameters<double> nom = Parameters<double>::table1();
  const Field fields[] = {Field::none, Field::fc, Field::b, Field::Ks, Field::JL, Field::m};
  const double levels[] = {-0.2, -0.1, 0.1, 0.2};
  std::printf(
      "| move | plant | max err move [rad] | max err [rad] | offset [rad] | residual [rad] | peak V [V] |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|\n");
  for (const TrackMove& mv : kTrackMoves) {
    bool want = argc <= 2;
    for (int i = 2; i < argc; ++i) want = want || std::strcmp(argv[i], mv.name) == 0;
    if (!want) continue;
    for (Field f : fields)
      for (double l : levels) {
        if (f == Field::none && l != -0.2) continue;
        if (f != Field::fc && (l == -0.1 || l == 0.1)) continue;
        const double rel = f == Field::none ? 0.0 : l;
        const TrackResult r = run_tracking(mv, mismatched(nom, f, rel), su);
        char label[32];
        if (f == Field::none)
          std::snprintf(label, sizeof label, "exact");
        else
          std::snprintf(label, sizeof label, "%s%+g%%", field_name(f), rel * 100);
        if (!r.ok) {
          std::printf("| %s | %s | failed: %s |\n", mv.name, label, r.error.c_str());
          continue;
        }
        std::printf("| %s | %s | %.3g | %.3g | %.3g | %.3g | %.3g |\n", mv.name, label, r.max_move_error,
                    r.max_error, r.offset, r.residual, r.peak_voltage);
        std::fflush(stdout);
      }
  }
}
