#include "mvip/verification/plots.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace mvip::verification {
namespace {

namespace fs = std::filesystem;

// gnuplot single-quoted string: a quote is doubled.
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// POSIX shell single-quoted word.
std::string sh_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void check_series(const std::vector<Series>& series, const std::string& png) {
  if (series.empty()) throw std::invalid_argument("plot " + png + ": no series");
  for (const auto& s : series) {
    if (s.xs.empty() || s.xs.size() != s.ys.size()) {
      throw std::invalid_argument("plot " + png + ": series '" + s.label + "' is empty or has " +
                                  std::to_string(s.xs.size()) + " xs for " + std::to_string(s.ys.size()) + " ys");
    }
  }
}

// One gnuplot data block per series (selected by `index`); non-finite values become NaN: a gap.
void write_data(const fs::path& dat, const std::vector<Series>& series) {
  std::ofstream out(dat);
  out.precision(10);
  for (const auto& s : series) {
    out << "# " << s.label << '\n';
    for (std::size_t i = 0; i < s.xs.size(); ++i) {
      const auto v = [](double x) { return std::isfinite(x) ? std::to_string(x) : std::string("NaN"); };
      out << v(s.xs[i]) << ' ' << v(s.ys[i]) << '\n';
    }
    out << "\n\n";
  }
  if (!out) throw std::runtime_error("plot: cannot write " + dat.string());
}

std::string script(const fs::path& png, const fs::path& dat, const std::string& title, const PlotAxes& axes,
                   const std::vector<Series>& series, const std::vector<bool>& as_points) {
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1000,620 noenhanced font 'Sans,10'\n"
     << "set output " << gp_quote(png.string()) << "\nset title " << gp_quote(title) << '\n'
     << "set xlabel " << gp_quote(axes.xlabel) << "\nset ylabel " << gp_quote(axes.ylabel) << '\n'
     << "set grid xtics ytics mxtics mytics\nset key outside right top\nset datafile missing 'NaN'\n";
  if (axes.log_x) gp << "set logscale x\nset format x '%g'\n";
  if (axes.log_y) gp << "set logscale y\n";
  if (axes.equal_aspect) gp << "set size ratio -1\n";
  gp << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    gp << (i ? ", \\\n     " : "") << gp_quote(dat.string()) << " index " << i << " using 1:2 with "
       << (as_points[i] ? "points pt 7 ps 0.8" : "lines lw 1.5") << " title " << gp_quote(series[i].label);
  }
  gp << '\n';
  return gp.str();
}

fs::path require_gnuplot(const fs::path& png) {
  const fs::path gnuplot = find_gnuplot();
  if (gnuplot.empty()) {
    throw std::runtime_error("plot " + png.string() + ": gnuplot not found on PATH (Debian package gnuplot-nox)");
  }
  return gnuplot;
}

void run_gnuplot(const fs::path& gnuplot, const fs::path& gp, const fs::path& png) {
  const fs::path log = fs::path(gp).replace_extension(".log");
  std::error_code ec;
  fs::remove(png, ec);
  const std::string command = sh_quote(gnuplot.string()) + " " + sh_quote(gp.string()) + " 2> " + sh_quote(log.string());
  const int rc = std::system(command.c_str());
  if (rc != 0 || !fs::exists(png) || fs::file_size(png) == 0) {
    std::ifstream in(log);
    std::stringstream err;
    err << in.rdbuf();
    throw std::runtime_error("plot " + png.string() + ": gnuplot failed (status " + std::to_string(rc) + "): " + err.str());
  }
  fs::remove(log, ec);  // only a failure's log is worth keeping
}

void draw(const fs::path& png, const std::string& title, const PlotAxes& axes, const std::vector<Series>& series,
          const std::vector<bool>& as_points) {
  check_series(series, png.string());
  const fs::path gnuplot = require_gnuplot(png);  // before writing anything
  if (png.has_parent_path()) fs::create_directories(png.parent_path());
  const fs::path dat = fs::path(png).replace_extension(".dat");
  const fs::path gp = fs::path(png).replace_extension(".gp");
  write_data(dat, series);
  std::ofstream(gp) << script(png, dat, title, axes, series, as_points);
  run_gnuplot(gnuplot, gp, png);
}

}  // namespace

fs::path find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "gnuplot";
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

void plot_lines(const fs::path& png, const std::string& title, const PlotAxes& axes, const std::vector<Series>& series) {
  draw(png, title, axes, series, std::vector<bool>(series.size(), axes.points));
}

void plot_bode(const fs::path& png, const std::string& title, const std::vector<BodeSeries>& bode) {
  std::vector<Series> series;
  std::vector<bool> as_points;
  for (const auto& b : bode) {
    Series s{b.label, {}, {}};
    for (const auto& p : b.points) {
      s.xs.push_back(p.frequency_hz);
      s.ys.push_back(20.0 * std::log10(p.magnitude));
    }
    series.push_back(std::move(s));
    as_points.push_back(b.label.rfind("tones", 0) == 0);
  }
  draw(png, title, {"frequency (Hz)", "transmissibility |a_floater / a_stator| (dB)", true, false, false, false}, series,
       as_points);
}

void plot_time_series(const fs::path& png, const std::string& title, const std::string& ylabel,
                      const std::vector<Series>& series) {
  plot_lines(png, title, {"time (s)", ylabel}, series);
}

void plot_xy(const fs::path& png, const std::string& title, const std::string& xlabel, const std::string& ylabel,
             const std::vector<Series>& series) {
  plot_lines(png, title, {xlabel, ylabel, false, false, true, false}, series);
}

}  // namespace mvip::verification
