// Offscreen figures: OpenGL through OSMesa draws the plot, FreeType sets the
// labels, libpng writes the file. One module for every figure in Undertow;
// a new figure is a short function on top of Canvas and Axes.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace undertow::render {

struct Color {
    float r = 0, g = 0, b = 0, a = 1;
};

inline constexpr Color kBlack{0, 0, 0, 1}, kWhite{1, 1, 1, 1}, kGrey{0.55f, 0.55f, 0.55f, 1},
    kRed{0.85f, 0.1f, 0.1f, 1}, kBlue{0.12f, 0.35f, 0.8f, 1}, kOrange{0.95f, 0.55f, 0.1f, 1};

// Perceptually uniform map of t in [0, 1] (viridis, sampled).
Color viridis(double t);

enum class Anchor { Left, Center, Right };

struct Point {
    double x, y;
};

// What a legend entry shows, so that it looks like what the plot drew.
enum class Mark { Line, Cross, CrossWithBar };

struct LegendEntry {
    std::string label;
    Color color;
    Mark mark = Mark::Line;
};

// Pixel canvas, origin at the top left, y down.
class Canvas {
  public:
    Canvas(int width, int height); // throws std::runtime_error if OSMesa fails
    ~Canvas();
    Canvas(const Canvas &) = delete;
    Canvas &operator=(const Canvas &) = delete;

    int width() const { return w_; }
    int height() const { return h_; }

    void clear(Color c);
    void fill_rect(double x0, double y0, double x1, double y1, Color c);
    // nx x ny cells, row-major from the top-left, into the rectangle.
    void cells(double x0, double y0, double x1, double y1, int nx, int ny,
               const std::vector<Color> &colors);
    void polyline(const std::vector<Point> &pts, Color c, float width = 1.5f);
    void segments(const std::vector<Point> &pairs, Color c, float width = 1.0f);
    void triangles(const std::vector<Point> &corners, Color c);
    void clip(double x0, double y0, double x1, double y1); // until unclip()
    void unclip();

    // Text is set after all GL drawing, at save time, so it is never covered;
    // until then the returned handle can still move it (a title making room
    // for a legend drawn later).
    size_t text(double x, double y, const std::string &s, double size_px, Color c,
                Anchor anchor = Anchor::Left, bool vertical = false);
    void move_text(size_t handle, double dx, double dy);
    double text_width(const std::string &s, double size_px) const;

    void save_png(const std::string &path); // throws std::runtime_error

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int w_, h_;
};

// A plot area mapping data coordinates into a pixel rectangle, with frame,
// ticks, tick labels, axis labels and a title.
class Axes {
  public:
    Axes(Canvas &canvas, double px0, double py0, double px1, double py1, double x0, double x1,
         double y0, double y1);

    double px(double x) const { return px0_ + (x - x0_) / (x1_ - x0_) * (px1_ - px0_); }
    double py(double y) const { return py1_ - (y - y0_) / (y1_ - y0_) * (py1_ - py0_); }

    void frame(const std::string &xlabel, const std::string &ylabel, const std::string &title);
    // Ticks every `step` on the y axis instead of the automatic ones (phases: 90).
    void y_tick_step(double step) { y_step_ = step; }
    // x ticks at the data's own nodes (frequencies of a sweep, bins), thinned
    // to every k-th when there are too many to label.
    void x_ticks_at(std::vector<double> nodes) { x_nodes_ = std::move(nodes); }
    // x is time in `unit_s` seconds since `epoch_unix_s`: ticks at whole UTC
    // days (or hours on a short span), labelled as dates.
    void x_dates(double epoch_unix_s, double unit_s) {
        date_epoch_ = epoch_unix_s, date_unit_ = unit_s;
    }
    // values[j * nx + i] at cell (i, j), j = 0 at y0 (bottom).
    void heatmap(int nx, int ny, const std::vector<double> &values, double vmin, double vmax);
    // A NaN in either coordinate breaks the line, so a gap stays a gap.
    void line(const std::vector<double> &xs, const std::vector<double> &ys, Color c,
              float width = 1.8f);
    void crosses(const std::vector<double> &xs, const std::vector<double> &ys, Color c,
                 double size_px = 5.0);
    void arrows(const std::vector<double> &xs, const std::vector<double> &ys,
                const std::vector<double> &us, const std::vector<double> &vs, double data_per_unit,
                Color c);
    // An arrow of `value` (in the data units the arrows were drawn in, with
    // the same data_per_unit) and its label, in the bottom-left corner.
    void reference_arrow(double value, double data_per_unit, const std::string &label, Color c);
    // In a corner of the plot (or the middle of its top or bottom edge) that
    // covers none of the points drawn so far; where every such place covers
    // data, in rows above the plot, the title lifted over them.
    void legend(const std::vector<LegendEntry> &entries);

  private:
    void note(double X, double Y); // a drawn point, in pixels, for the legend's placement
    void legend_glyph(double x, double y, const LegendEntry &e);
    Canvas &c_;
    double px0_, py0_, px1_, py1_, x0_, x1_, y0_, y1_;
    double y_step_ = 0;
    std::vector<double> x_nodes_;
    double date_epoch_ = 0, date_unit_ = 0;
    std::vector<Point> drawn_;
    size_t title_ = SIZE_MAX;
    double title_lift_ = 0; // how far a legend above the plot pushed the title up
};

// A vertical colour bar with ticks and a label.
void colorbar(Canvas &c, double px0, double py0, double px1, double py1, double vmin, double vmax,
              const std::string &label);

// Round tick positions covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// Multiples of step within [lo, hi].
std::vector<double> ticks_every(double lo, double hi, double step);

// A copy of (xs, ys) with a NaN point wherever x jumps by more than max_step,
// so that Axes::line does not join across a gap in a record.
void break_at_gaps(std::vector<double> &xs, std::vector<std::vector<double> *> ys, double max_step);
std::string tick_label(double v, double step);
// Degrees made continuous along a sweep (no jump of more than 180 between
// neighbours), so that a phase crossing ±180 reads as the smooth curve it is.
std::vector<double> unwrap_degrees(const std::vector<double> &deg);
// "2021-03-04" (or "03-04 18:00" when with_time) for a Unix time, UTC.
std::string utc_date_label(double unix_s, bool with_time);

} // namespace undertow::render
