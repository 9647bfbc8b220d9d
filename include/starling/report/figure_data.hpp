#pragma once
// The gnuplot data files of one run: its recorded series regrouped and
// converted for plotting (heading unwrapped in degrees, leader airspeed and
// heading from its velocity, obstacles as outlines and swept regions).
// Files are written into a scratch directory with names "<tag>_<kind>.dat".

#include <filesystem>
#include <string>
#include <vector>

#include "starling/report/run_data.hpp"

namespace starling::report {

/// Axis ranges shared by the panels of one figure (m), so side-by-side panels compare.
struct Extent {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1, z0 = 0, z1 = 1;
};

/// Data ranges of the plotted series (NaN-free), merged over the runs of one figure
/// so that panels side by side share their axes.
struct SeriesRanges {
  double t1 = 1;                  ///< s, last sample time
  double V0 = 0, V1 = 1;          ///< m/s
  double psi0 = 0, psi1 = 1;      ///< deg, unwrapped
  double h0 = 0, h1 = 1;          ///< m
  double order0 = 0;              ///< lowest order parameter
  double e_max = 1;               ///< m, largest position tracking error
  double eh0 = -1, eh1 = 1;       ///< m, altitude error range
  double safety0 = 1;             ///< lowest safety
  double clear0 = 0, clear1 = 1;  ///< m, per-obstacle minimum clearance range
  int uav_count = 1;
  void merge(const SeriesRanges& other);
};

/// Bounding box of the UAV and leader paths of `runs`, padded by 10 % (at least 10 m).
Extent flight_extent(const std::vector<const RunData*>& runs);

/// Writes into `dir`, each number in shortest round-trip form, `NaN` for
/// non-finite values (gnuplot leaves a gap there):
///   <tag>_uav.dat       one block per UAV (gnuplot `index id`): t x y h V psi_deg
///   <tag>_leader.dat    t x y h V psi_deg
///   <tag>_metrics.dat   t order safety tracking_error altitude_error collective evading following
///   <tag>_clear.dat     one block per obstacle (`index id`): t min_clearance
///   <tag>_obs_xy.dat    obstacle outlines at t = 0 as closed polygons (blank-line separated)
///   <tag>_zone_xy.dat   virtual-zone outlines (surface + virtual_zone_clearance) of static obstacles
///   <tag>_swept_xy.dat  moving obstacles: outlines along their path (the swept region)
///   <tag>_path_xy.dat   moving obstacles: centre paths (x y h; cylinders at extent.z0, the floor)
///   <tag>_obs3d.dat     obstacle surfaces for `splot ... with pm3d`, cut to extent.z0..z1;
///                       moving ones at a few times along the path
/// Headings are unwrapped per UAV and shifted by whole turns to end nearest the
/// leader's final heading, so a swarm flying through +-180 deg draws no jumps.
/// Returns the ranges of what was written.
SeriesRanges write_figure_data(const RunData& run, const Extent& extent, const std::filesystem::path& dir,
                               const std::string& tag);

/// True if at least one obstacle of the run moves.
bool has_moving_obstacles(const RunData& run);

}  // namespace starling::report
