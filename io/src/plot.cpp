#include "fsmc/io/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/fork_join.hpp"
#include "fsmc/io/output_folder.hpp"
#include "fsmc/io/results.hpp"
#include "fsmc/io/text_file.hpp"
#include "whole_file_writer.hpp"

namespace fsmc::io {

namespace {

namespace fs = std::filesystem;

//! A gnuplot string literal: double quotes, with backslashes, double quotes and backquotes
//! escaped. gnuplot runs `command` inside a double-quoted string (its command substitution), so
//! an unescaped backquote in a title or a path (a scenario's name, $TMPDIR) would run a program.
std::string gnuplot_quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"' || c == '`') out += '\\';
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

//! The folder for the plots' scratch files: $TMPDIR, else /tmp. InputError naming TMPDIR when it
//! is not a folder this process can write (the raw filesystem error said neither).
fs::path scratch_parent() {
  std::error_code error;
  const fs::path temporary = fs::temp_directory_path(error);
  const char* variable = std::getenv("TMPDIR");
  const std::string named = variable != nullptr && *variable != '\0' ? "TMPDIR '" + std::string(variable) + "'" : "'/tmp'";
  if (error)
    throw InputError(named + ": " + error.message() + "; gnuplot's scratch files go there: set TMPDIR to a folder you can "
                                                      "write, or unset it; nothing was written");
  if (::access(temporary.c_str(), W_OK | X_OK) != 0)
    throw InputError(named + ": cannot be written (" + std::strerror(errno) +
                     "); gnuplot's scratch files go there: set TMPDIR to a folder you can write; nothing was written");
  return temporary;
}

//! A private folder for the data files, the script and the image, removed when the plot is done;
//! its name carries the PID, so that what a killed run left is removed by the next plot.
class PlotScratch {
public:
  PlotScratch() {
    const fs::path temporary = scratch_parent();
    remove_stale_entries(temporary, "fsmc-plot-");
    std::string pattern = (temporary / ("fsmc-plot-" + std::to_string(::getpid()) + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) throw OutputError("plot: cannot create a temporary folder");
    path_ = pattern;
  }
  ~PlotScratch() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  PlotScratch(const PlotScratch&) = delete;
  PlotScratch& operator=(const PlotScratch&) = delete;
  [[nodiscard]] const fs::path& path() const noexcept { return path_; }

private:
  fs::path path_;
};

//! Runs `gnuplot SCRIPT` from an argument vector (no shell: nothing in a path is interpreted),
//! its stderr into `errors`, and returns its wait status.
int run_gnuplot(const fs::path& script, const fs::path& errors) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::string program = "gnuplot", argument = script.string();
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t child = 0;
  const int started = ::posix_spawnp(&child, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) throw OutputError(std::string("plot: cannot start gnuplot: ") + std::strerror(started));
  int status = 0;
  // A signal handler (tune's Ctrl-C) interrupts the wait, not gnuplot.
  while (::waitpid(child, &status, 0) < 0)
    if (errno != EINTR) throw OutputError(std::string("plot: cannot wait for gnuplot: ") + std::strerror(errno));
  return status;
}

void write_series(const PlotSeries& all, const fs::path& file) {
  if (all.x.size() != all.y.size())
    throw std::invalid_argument("plot: series '" + all.title + "' has " + std::to_string(all.x.size()) +
                                " x values but " + std::to_string(all.y.size()) + " y values");
  const PlotSeries series = decimated(all);
  std::string text;
  for (std::size_t i = 0; i < series.x.size(); ++i) {
    // A non-finite value is a gap in the curve, not an error.
    if (std::isfinite(series.x[i]) && std::isfinite(series.y[i]))
      text += format_number(series.x[i]) + ' ' + format_number(series.y[i]) + '\n';
    else
      text += '\n';
  }
  detail::write_whole_file(file, text, "plot: " + file.string(), detail::FileSync::scratch);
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

PlotSeries decimated(const PlotSeries& series, std::size_t max_points) {
  const std::size_t n = std::min(series.x.size(), series.y.size());
  if (n <= max_points || max_points < 3) return series;
  PlotSeries out = series;
  out.x.clear();
  out.y.clear();
  const std::size_t buckets = max_points / 3;  // lowest, highest, and a gap where one is needed
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t first = b * n / buckets, last = (b + 1) * n / buckets;
    std::size_t low = last, high = last;
    bool gap = false;
    for (std::size_t i = first; i < last; ++i) {
      if (!std::isfinite(series.x[i]) || !std::isfinite(series.y[i])) {
        gap = true;
        continue;
      }
      if (low == last || series.y[i] < series.y[low]) low = i;
      if (high == last || series.y[i] > series.y[high]) high = i;
    }
    if (low != last) {
      for (const std::size_t i : {std::min(low, high), std::max(low, high)}) {
        out.x.push_back(series.x[i]);
        out.y.push_back(series.y[i]);
        if (low == high) break;
      }
    }
    if (gap) {
      out.x.push_back(std::nan(""));
      out.y.push_back(std::nan(""));
    }
  }
  return out;
}

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  std::string_view folders = path != nullptr ? path : "/usr/bin:/bin";
  while (true) {
    const auto colon = folders.find(':');
    const std::string_view folder = folders.substr(0, colon);
    const fs::path candidate = fs::path(folder.empty() ? "." : std::string(folder)) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return true;
    if (colon == std::string_view::npos) return false;
    folders.remove_prefix(colon + 1);
  }
}

void require_gnuplot(std::string_view figures, std::string_view without) {
  (void)scratch_parent();  // before the work, as gnuplot itself
  if (gnuplot_available()) return;
  throw OutputError("gnuplot is not on the PATH, and it draws " + std::string(figures) +
                           "; install gnuplot (Debian: gnuplot-nox) or " + std::string(without) +
                           "; nothing was written");
}

namespace {

//! The PNG's bytes; `named` (the target file, or "plot") starts the message of a failure.
std::string render_figure(const Figure& figure, const std::string& named) {
  if (figure.panels.empty()) throw std::invalid_argument("plot: the figure has no panels");
  const int columns = std::max(1, figure.columns);
  const int rows = static_cast<int>((figure.panels.size() + columns - 1) / columns);

  PlotScratch scratch;
  const fs::path partial = scratch.path() / "figure.png";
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
  detail::write_whole_file(script_file, script.str(), "plot: " + script_file.string(), detail::FileSync::scratch);
  const int status = run_gnuplot(script_file, errors);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string message = read_text_file(errors.string());
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    const auto last_line = message.rfind('\n');
    if (last_line != std::string::npos) message = message.substr(last_line + 1);
    throw OutputError(named + ": gnuplot failed" + (message.empty() ? "" : ": " + message));
  }
  return read_text_file(partial.string());
}

}  // namespace

std::string render_png_bytes(const Figure& figure) { return render_figure(figure, "plot"); }

std::vector<std::string> render_png_bytes(std::span<const Figure> figures, unsigned threads) {
  std::vector<std::string> pngs(figures.size());
  ForkJoin(static_cast<int>(threads)).run(figures.size(),
                                          [&](std::size_t i, std::size_t) { pngs[i] = render_png_bytes(figures[i]); });
  return pngs;
}

void render_png(const Figure& figure, const fs::path& png) { replace_files({{png, render_figure(figure, png.string())}}); }

}  // namespace fsmc::io
