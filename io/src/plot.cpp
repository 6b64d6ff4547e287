#include "fsmc/io/plot.hpp"

#include <algorithm>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fsmc/io/results.hpp"
#include "fsmc/io/text_file.hpp"

namespace fsmc::io {

namespace {

namespace fs = std::filesystem;

//! A gnuplot string literal: double quotes, with backslashes and double quotes escaped (gnuplot
//! 5.4 does not accept a doubled quote inside single quotes).
std::string gnuplot_quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"') out += '\\';
    if (c != '\n') out += c;
  }
  return out + "\"";
}

const char* style_words(SeriesStyle style) {
  switch (style) {
    case SeriesStyle::lines: return "lines";
    case SeriesStyle::points: return "points pt 7 ps 0.6";
    case SeriesStyle::lines_points: return "linespoints pt 7 ps 0.6";
    case SeriesStyle::steps: return "steps";
    case SeriesStyle::impulses: return "impulses";
  }
  return "lines";
}

//! A private folder for the data files and the script, removed when the plot is done.
class ScratchFolder {
public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "fsmc-plot-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("plot: cannot create a temporary folder");
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  [[nodiscard]] const fs::path& path() const noexcept { return path_; }

private:
  fs::path path_;
};

void write_series(const PlotSeries& series, const fs::path& file) {
  if (series.x.size() != series.y.size())
    throw std::invalid_argument("plot: series '" + series.title + "' has " + std::to_string(series.x.size()) +
                                " x values but " + std::to_string(series.y.size()) + " y values");
  std::ofstream out(file);
  for (std::size_t i = 0; i < series.x.size(); ++i) {
    // A non-finite value is a gap in the curve, not an error.
    if (std::isfinite(series.x[i]) && std::isfinite(series.y[i]))
      out << format_number(series.x[i]) << ' ' << format_number(series.y[i]) << '\n';
    else
      out << '\n';
  }
  if (!out) throw std::runtime_error("plot: cannot write " + file.string());
}

void write_panel(std::ostream& script, const PlotPanel& panel, std::size_t panel_index, const fs::path& folder) {
  script << "set title " << gnuplot_quoted(panel.title) << "\n"
         << "set xlabel " << gnuplot_quoted(panel.x_label) << "\n"
         << "set ylabel " << gnuplot_quoted(panel.y_label) << "\n"
         // Without a titled series gnuplot would still draw the key's empty box.
         << (std::any_of(panel.series.begin(), panel.series.end(), [](const PlotSeries& s) { return !s.title.empty(); })
                 // gnuplot keeps "outside" from an earlier panel unless told "inside" again.
                 ? "set key " + std::string(panel.legend_position.find("outside") == std::string::npos ? "inside " : "") +
                       panel.legend_position + " box opaque\n"
                 : std::string("unset key\n"))
         << (panel.log_x ? "set logscale x\nset format x \"%g\"\n" : "unset logscale x\nset format x\n")
         << (panel.log_y ? "set logscale y\nset format y \"%g\"\n" : "unset logscale y\nset format y\n")
         << (panel.equal_axes ? "set size ratio -1\n" : "set size noratio\n");
  if (panel.x_range)
    script << "set xrange [" << format_number(panel.x_range->first) << ":" << format_number(panel.x_range->second) << "]\n";
  else
    script << "set autoscale x\n";
  if (panel.y_range)
    script << "set yrange [" << format_number(panel.y_range->first) << ":" << format_number(panel.y_range->second) << "]\n";
  else
    script << "set autoscale y\n";

  std::vector<std::string> parts;
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const PlotSeries& series = panel.series[s];
    if (series.x.empty()) continue;
    std::ostringstream name;  // (not "p" + std::to_string(...): GCC 12 raises a false -Wrestrict there)
    name << 'p' << panel_index << 's' << s << ".dat";
    const fs::path data = folder / name.str();
    write_series(series, data);
    std::ostringstream part;
    part << gnuplot_quoted(data.string()) << " using 1:2 with " << style_words(series.style) << " lw "
         << format_number(series.line_width);
    if (!series.color.empty()) part << " lc rgb " << gnuplot_quoted(series.color);
    if (series.dashed) part << " dt 2";
    if (series.title.empty())
      part << " notitle";
    else
      part << " title " << gnuplot_quoted(series.title);
    parts.push_back(part.str());
  }
  if (parts.empty()) {
    // gnuplot cannot plot nothing; an empty panel still shows its axes and title.
    script << "set xrange [0:1]\nset yrange [0:1]\nset label 1 'no data' at graph 0.5, 0.5 center\n"
           << "plot -1 notitle\nunset label 1\n";
    return;
  }
  script << "plot ";
  for (std::size_t i = 0; i < parts.size(); ++i) script << (i ? ", \\\n     " : "") << parts[i];
  script << "\n";
}

}  // namespace

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void render_png(const Figure& figure, const fs::path& png) {
  if (figure.panels.empty()) throw std::invalid_argument("plot: the figure has no panels");
  const int columns = std::max(1, figure.columns);
  const int rows = static_cast<int>((figure.panels.size() + columns - 1) / columns);

  ScratchFolder scratch;
  // gnuplot writes next to the target, and the result is renamed into place only on success.
  const fs::path partial = png.string() + ".partial-" + std::to_string(::getpid());
  std::ostringstream script;
  script << "set terminal pngcairo size " << figure.width_px << "," << figure.height_px
         << " noenhanced font 'DejaVu Sans,10'\n"
         << "set output " << gnuplot_quoted(partial.string()) << "\n"
         << "set grid\n"
         << "set multiplot layout " << rows << "," << columns << " title " << gnuplot_quoted(figure.title)
         << " font 'DejaVu Sans,12'\n";
  for (std::size_t i = 0; i < figure.panels.size(); ++i) write_panel(script, figure.panels[i], i, scratch.path());
  script << "unset multiplot\nset output\n";

  const fs::path script_file = scratch.path() / "figure.gp";
  const fs::path errors = scratch.path() / "gnuplot.err";
  std::ofstream(script_file) << script.str();
  const std::string command = "gnuplot " + gnuplot_quoted(script_file.string()) + " 2>" + gnuplot_quoted(errors.string());
  const int status = std::system(command.c_str());
  std::error_code ignored;
  if (status != 0) {
    fs::remove(partial, ignored);
    std::string message = read_text_file(errors.string());
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    const auto last_line = message.rfind('\n');
    if (last_line != std::string::npos) message = message.substr(last_line + 1);
    throw std::runtime_error(png.string() + ": gnuplot failed" + (message.empty() ? "" : ": " + message));
  }
  std::error_code renamed;
  fs::rename(partial, png, renamed);
  if (renamed) {
    fs::remove(partial, ignored);
    throw std::runtime_error(png.string() + ": cannot write the file");
  }
}

}  // namespace fsmc::io
