// The campaign's PNG plots, drawn by gnuplot (Debian gnuplot-nox, terminal
// pngcairo). Each plot writes <name>.dat and <name>.gp next to <name>.png, so
// a figure can be re-drawn or inspected without re-running the campaign.
//
// Throws std::invalid_argument on bad series (none, empty, xs/ys of different
// length) and std::runtime_error if gnuplot is not on PATH or fails (with its
// stderr, also kept in <name>.log): a missing plot is an error, never
// silently skipped.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "mvip/verification/metrics.hpp"

namespace mvip::verification {

struct Series {
  std::string label;
  std::vector<double> xs, ys;
};

struct BodeSeries {
  std::string label;
  std::vector<TonePoint> points;
};

struct PlotAxes {
  std::string xlabel, ylabel;
  bool log_x = false, log_y = false;
  bool equal_aspect = false;  // one unit on x is as long as one on y (trajectories)
  bool points = false;        // markers instead of lines (stepped-sine points)
};

// The general plot the others are made of.
void plot_lines(const std::filesystem::path& png, const std::string& title, const PlotAxes& axes,
                const std::vector<Series>& series);

// Transmissibility magnitude in dB against log frequency (paper Fig. 15).
// Series whose label starts with "tones" are drawn as points, the rest as lines.
void plot_bode(const std::filesystem::path& png, const std::string& title, const std::vector<BodeSeries>& series);

// ys against time (s).
void plot_time_series(const std::filesystem::path& png, const std::string& title, const std::string& ylabel,
                      const std::vector<Series>& series);

// A trajectory in a plane, equal scales (paper Fig. 13).
void plot_xy(const std::filesystem::path& png, const std::string& title, const std::string& xlabel,
             const std::string& ylabel, const std::vector<Series>& series);

// Where gnuplot is on PATH, or empty.
std::filesystem::path find_gnuplot();

}  // namespace mvip::verification
