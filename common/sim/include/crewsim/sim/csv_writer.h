// The time-series CSV of `crewsim simulate`: one row per sample.
//   t_s, distance_m, speed_mps, accel_mps2, heave_m, pitch_rad, then for each
//   seat i (1 = bow): phi_<i>_rad, F_<i>_N, Px_<i>_N, Py_<i>_N, Qy_<i>_N,
//   Tx_<i>_N, Ms_<i>_Nm, Mh_<i>_Nm, Mk_<i>_Nm, seat_<i>_m
// F is the seat's summed handle force, P and Q act on the rower (hull frame,
// x toward the bow), T is the summed oarlock force on the hull.
#pragma once

#include <cstdio>
#include <string>

#include "crewsim/physics/crew_boat_simulator.h"

namespace crewsim::sim {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, int n_seats);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  void Write(const physics::BoatSample& s);
  long rows() const { return rows_; }

 private:
  void Put(double v);
  std::FILE* f_ = nullptr;
  std::string path_;
  char buf_[1 << 16];
  std::size_t used_ = 0;
  long rows_ = 0;
};

}  // namespace crewsim::sim
