// A small builder for docs/results.md: provenance line, sections, paragraphs,
// figure tables ({quantity, paper, measured, unit, met, note}) and image
// links. It only formats; every number comes from the run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mvip::verification {

enum class Met { kYes, kNo, kNotApplicable };
Met met_if(bool condition);
std::string met_text(Met met);  // "yes", "no", "—"

struct ResultRow {
  std::string quantity;
  std::string paper;     // the paper's value as text, e.g. "-40 dB/dec (Fig. 15)", or "—"
  std::string measured;  // format_value(...) of the run's number
  std::string unit;
  Met met = Met::kNotApplicable;
  std::string note;
};

// The line at the top: how the file was made. command holds no machine path
// (the runner's portable_command); dirty says why the numbers may not be the
// commit's (empty: made from a clean tree at that commit, by a binary built
// from it).
struct Provenance {
  std::string command, date_utc, commit, machine, dirty;
};
// date now (UTC, ISO 8601) and the machine (cores, CPU model; no host name).
Provenance describe_run(std::string command, std::string commit, std::string dirty = {});

// `significant` digits, no exponent for ordinary magnitudes; "n/a" for NaN/inf.
std::string format_value(double value, int significant = 3);

class ReportBuilder {
 public:
  ReportBuilder(std::string title, Provenance provenance);

  ReportBuilder& section(const std::string& title);     // ##
  ReportBuilder& subsection(const std::string& title);  // ###
  ReportBuilder& paragraph(const std::string& text);
  ReportBuilder& bullets(const std::vector<std::string>& items);
  ReportBuilder& table(const std::vector<ResultRow>& rows);
  // relative_path: relative to the results.md, e.g. "results/bode_x.png".
  // Throws std::invalid_argument for an absolute path or one with "..".
  ReportBuilder& image(const std::string& alt, const std::string& relative_path);

  std::string markdown() const;
  // Writes markdown() to file (creating its directory); throws std::runtime_error if it cannot.
  void write(const std::filesystem::path& file) const;

 private:
  std::string text_;
};

}  // namespace mvip::verification
