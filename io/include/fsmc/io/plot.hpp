// Figures as PNG through gnuplot (Debian's gnuplot-nox), one mechanism for every figure we draw.
//
// A Figure is a grid of panels; each panel has labelled axes (say the units in the label) and
// any number of series, each with a legend title. render_png writes the data and a gnuplot script
// to a private temporary folder (`$TMPDIR/fsmc-plot-PID-*`, removed by the next plot if the run
// was killed), runs gnuplot from an argument vector (never through a shell; titles and paths are
// escaped so that gnuplot's own command substitution cannot run either), and moves the PNG into
// place only when gnuplot succeeded: a failed plot leaves no file behind and throws
// std::runtime_error with gnuplot's own message.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fsmc::io {

enum class SeriesStyle { lines, points, lines_points, steps, impulses };

struct PlotSeries {
  std::string title;  //!< legend entry; empty: no legend entry
  std::vector<double> x;
  std::vector<double> y;
  SeriesStyle style = SeriesStyle::lines;
  double line_width = 1.5;
  std::string color;  //!< gnuplot colour name or "#rrggbb"; empty: the default cycle
  bool dashed = false;
};

struct PlotPanel {
  std::string title;
  std::string x_label;  //!< e.g. "t (s)"
  std::string y_label;  //!< e.g. "theta (rad)"
  std::vector<PlotSeries> series;
  bool log_x = false;
  bool log_y = false;
  std::optional<std::pair<double, double>> x_range;
  std::optional<std::pair<double, double>> y_range;
  bool equal_axes = false;  //!< same scale on x and y (paths in the plane)
  std::string legend_position = "top right";  //!< gnuplot `set key` position words
};

struct Figure {
  std::string title;
  std::vector<PlotPanel> panels;
  int columns = 1;  //!< panels are laid out row by row in this many columns
  int width_px = 1200;
  int height_px = 800;
};

//! A series drawn with more points than this is decimated(): gnuplot's time grows with every row
//! it draws, and a figure 1200 pixels wide cannot show more points than this anyway.
inline constexpr std::size_t max_plotted_points = 20'000;

//! At most `max_points` points that draw like `series` at a figure's resolution: the samples are
//! split into consecutive buckets, each drawn by its lowest and its highest point in the order
//! they come (the envelope a line of a million points fills); a bucket with a non-finite value
//! ends with a gap. A series of at most `max_points` is returned as it is.
[[nodiscard]] PlotSeries decimated(const PlotSeries& series, std::size_t max_points = max_plotted_points);

//! Renders `figure` to `png`, replaced atomically (io::replace_files). Throws std::runtime_error on failure.
void render_png(const Figure& figure, const std::filesystem::path& png);
//! The PNG's bytes, for outputs that are written together with others.
[[nodiscard]] std::string render_png_bytes(const Figure& figure);
//! The PNGs' bytes of several figures, in their order. gnuplot is a process of its own, so they
//! are drawn `threads` at a time (0: one per core). When drawings fail, the first failing figure's
//! error is thrown, after every drawing has ended.
[[nodiscard]] std::vector<std::string> render_png_bytes(std::span<const Figure> figures, unsigned threads = 0);

//! True when a gnuplot executable is on the PATH.
[[nodiscard]] bool gnuplot_available();

//! The one gnuplot policy of the commands: one that will draw figures calls this before it
//! computes anything, so that a missing gnuplot costs no work and writes nothing (rather than a
//! run that skips a figure silently, or fails after minutes of work). std::runtime_error
//! "gnuplot is not on the PATH, and it draws <figures>; install gnuplot (Debian: gnuplot-nox) or
//! <without>; nothing was written" when gnuplot_available() is false.
void require_gnuplot(std::string_view figures, std::string_view without);

}  // namespace fsmc::io
