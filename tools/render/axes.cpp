#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>

#include "render/figure.hpp"

namespace undertow::render {

Color viridis(double t) {
    // viridis at 9 stops; linear in between is indistinguishable at plot size.
    static const float k[9][3] = {
        {0.267f, 0.005f, 0.329f}, {0.283f, 0.141f, 0.458f}, {0.254f, 0.265f, 0.530f},
        {0.207f, 0.372f, 0.553f}, {0.164f, 0.471f, 0.558f}, {0.128f, 0.567f, 0.551f},
        {0.135f, 0.659f, 0.518f}, {0.478f, 0.821f, 0.318f}, {0.993f, 0.906f, 0.144f}};
    if (!std::isfinite(t)) return kGrey;
    t = std::clamp(t, 0.0, 1.0) * 8.0;
    const int i = std::min(7, static_cast<int>(t));
    const float f = static_cast<float>(t - i);
    return {k[i][0] + f * (k[i + 1][0] - k[i][0]), k[i][1] + f * (k[i + 1][1] - k[i][1]),
            k[i][2] + f * (k[i + 1][2] - k[i][2]), 1.0f};
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
    std::vector<double> out;
    if (!(hi > lo)) return {lo};
    const double raw = (hi - lo) / std::max(1, target);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
        out.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
    return out;
}

std::vector<double> ticks_every(double lo, double hi, double step) {
    std::vector<double> out;
    if (!(step > 0) || !(hi >= lo)) return {lo};
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
        out.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
    return out;
}

void break_at_gaps(std::vector<double> &xs, std::vector<std::vector<double> *> ys,
                   double max_step) {
    std::vector<double> x2;
    std::vector<std::vector<double>> y2(ys.size());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (size_t i = 0; i < xs.size(); ++i) {
        if (i > 0 && xs[i] - xs[i - 1] > max_step) {
            x2.push_back(nan);
            for (auto &y : y2) y.push_back(nan);
        }
        x2.push_back(xs[i]);
        for (size_t k = 0; k < ys.size(); ++k) y2[k].push_back((*ys[k])[i]);
    }
    xs = std::move(x2);
    for (size_t k = 0; k < ys.size(); ++k) *ys[k] = std::move(y2[k]);
}

std::string tick_label(double v, double step) {
    int decimals = 0;
    while (decimals < 6 && std::fabs(step * std::pow(10.0, decimals) -
                                     std::round(step * std::pow(10.0, decimals))) > 1e-6)
        ++decimals;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::vector<double> unwrap_degrees(const std::vector<double> &deg) {
    std::vector<double> out(deg);
    double shift = 0;
    for (size_t i = 1; i < out.size(); ++i) {
        if (!std::isfinite(deg[i]) || !std::isfinite(deg[i - 1])) {
            out[i] = deg[i] + shift;
            continue;
        }
        const double jump = deg[i] - deg[i - 1];
        shift -= 360.0 * std::round(jump / 360.0);
        out[i] = deg[i] + shift;
    }
    return out;
}

std::string utc_date_label(double unix_s, bool with_time) {
    const std::time_t t = static_cast<std::time_t>(std::floor(unix_s + 0.5));
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, with_time ? "%m-%d %H:%M" : "%Y-%m-%d", &tm);
    return buf;
}

namespace {

struct Tick {
    double at;
    std::string label;
};

// Tick positions and labels along x: the data's nodes, dates, or round numbers.
std::vector<Tick> x_axis_ticks(const std::vector<double> &nodes, double date_epoch,
                               double date_unit, double x0, double x1, double pixels,
                               const Canvas &c, double fs) {
    std::vector<Tick> out;
    if (!nodes.empty()) {
        std::vector<double> in;
        for (double v : nodes)
            if (v >= x0 - 1e-9 * (x1 - x0) && v <= x1 + 1e-9 * (x1 - x0)) in.push_back(v);
        double step = 0;
        for (size_t i = 1; i < in.size(); ++i)
            if (in[i] - in[i - 1] > 0)
                step = step > 0 ? std::min(step, in[i] - in[i - 1]) : in[i] - in[i - 1];
        double widest = 0;
        for (double v : in) widest = std::max(widest, c.text_width(tick_label(v, step), fs));
        const size_t fit = std::max<size_t>(2, static_cast<size_t>(pixels / (widest + 24)));
        const size_t every = (in.size() + fit - 1) / fit;
        for (size_t i = 0; i < in.size(); i += std::max<size_t>(1, every))
            out.push_back({in[i], tick_label(in[i], step * static_cast<double>(every))});
        return out;
    }
    if (date_unit > 0) {
        const double s0 = date_epoch + x0 * date_unit, s1 = date_epoch + x1 * date_unit;
        const double h = 3600, d = 86400;
        const double widest = c.text_width("2000-00-00", fs);
        const double fit = std::max(2.0, pixels / (widest + 30));
        double step = 365 * d;
        for (double cand : {h, 2 * h, 3 * h, 6 * h, 12 * h, d, 2 * d, 5 * d, 7 * d, 14 * d, 30 * d,
                            60 * d, 90 * d, 180 * d, 365 * d})
            if ((s1 - s0) / cand <= fit) {
                step = cand;
                break;
            }
        if (step < 30 * d) {
            for (double t = std::ceil(s0 / step - 1e-9) * step; t <= s1 + 1e-9 * step; t += step)
                out.push_back({(t - date_epoch) / date_unit, utc_date_label(t, step < d)});
            return out;
        }
        // Long spans tick on the first of a month, every 1, 2, 3, 6 or 12 months.
        const int months = step <= 30 * d    ? 1
                           : step <= 60 * d  ? 2
                           : step <= 90 * d  ? 3
                           : step <= 180 * d ? 6
                                             : 12;
        const std::time_t first = static_cast<std::time_t>(std::floor(s0));
        std::tm tm{};
        gmtime_r(&first, &tm);
        tm.tm_mday = 1, tm.tm_hour = tm.tm_min = tm.tm_sec = 0;
        tm.tm_mon -= tm.tm_mon % months;
        for (int guard = 0; guard < 2000; ++guard, tm.tm_mon += months) {
            std::tm probe = tm;
            const double t = static_cast<double>(timegm(&probe));
            if (t > s1) break;
            if (t >= s0) out.push_back({(t - date_epoch) / date_unit, utc_date_label(t, false)});
        }
        return out;
    }
    const std::vector<double> t = nice_ticks(x0, x1);
    const double step = t.size() > 1 ? t[1] - t[0] : 1.0;
    for (double v : t) out.push_back({v, tick_label(v, step)});
    return out;
}

} // namespace

Axes::Axes(Canvas &canvas, double px0, double py0, double px1, double py1, double x0, double x1,
           double y0, double y1)
    : c_(canvas), px0_(px0), py0_(py0), px1_(px1), py1_(py1), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {}

void Axes::frame(const std::string &xlabel, const std::string &ylabel, const std::string &title) {
    const double fs = 14.0;
    c_.polyline({{px0_, py0_}, {px1_, py0_}, {px1_, py1_}, {px0_, py1_}, {px0_, py0_}}, kBlack,
                1.2f);
    const std::vector<Tick> xt =
        x_axis_ticks(x_nodes_, date_epoch_, date_unit_, x0_, x1_, px1_ - px0_, c_, fs);
    std::vector<double> yt = y_step_ > 0 ? ticks_every(y0_, y1_, y_step_) : nice_ticks(y0_, y1_);
    std::vector<Point> ticks;
    const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
    for (const Tick &t : xt) {
        ticks.push_back({px(t.at), py1_});
        ticks.push_back({px(t.at), py1_ + 6});
        c_.text(px(t.at), py1_ + 8 + fs, t.label, fs, kBlack, Anchor::Center);
    }
    double widest = 0;
    for (double v : yt) {
        ticks.push_back({px0_ - 6, py(v)});
        ticks.push_back({px0_, py(v)});
        const std::string s = tick_label(v, ys);
        widest = std::max(widest, c_.text_width(s, fs));
        c_.text(px0_ - 9, py(v) + fs * 0.35, s, fs, kBlack, Anchor::Right);
    }
    c_.segments(ticks, kBlack, 1.0f);
    c_.text((px0_ + px1_) / 2, py1_ + 2.9 * fs, xlabel, fs + 1, kBlack, Anchor::Center);
    c_.text(px0_ - widest - 16 - fs * 0.8, (py0_ + py1_) / 2, ylabel, fs + 1, kBlack,
            Anchor::Center, true);
    title_ =
        c_.text((px0_ + px1_) / 2, py0_ - 10 - title_lift_, title, fs + 3, kBlack, Anchor::Center);
}

void Axes::heatmap(int nx, int ny, const std::vector<double> &values, double vmin, double vmax) {
    std::vector<Color> colors(static_cast<size_t>(nx * ny));
    // Canvas rows run top-down; data rows bottom-up.
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            colors[static_cast<size_t>((ny - 1 - j) * nx + i)] =
                viridis((values[static_cast<size_t>(j * nx + i)] - vmin) / (vmax - vmin));
    c_.cells(px0_, py0_, px1_, py1_, nx, ny, colors);
}

void Axes::line(const std::vector<double> &xs, const std::vector<double> &ys, Color c,
                float width) {
    std::vector<Point> pts;
    c_.clip(px0_, py0_, px1_, py1_);
    for (size_t i = 0; i <= xs.size(); ++i) {
        if (i == xs.size() || !std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
            if (pts.size() > 1) c_.polyline(pts, c, width);
            pts.clear();
            continue;
        }
        pts.push_back({px(xs[i]), py(ys[i])});
        note(pts.back().x, pts.back().y);
    }
    c_.unclip();
}

void Axes::crosses(const std::vector<double> &xs, const std::vector<double> &ys, Color c,
                   double s) {
    std::vector<Point> seg;
    for (size_t i = 0; i < xs.size(); ++i) {
        const double X = px(xs[i]), Y = py(ys[i]);
        note(X, Y);
        seg.insert(seg.end(), {{X - s, Y - s}, {X + s, Y + s}, {X - s, Y + s}, {X + s, Y - s}});
    }
    c_.clip(px0_, py0_, px1_, py1_);
    c_.segments(seg, c, 2.0f);
    c_.unclip();
}

void Axes::arrows(const std::vector<double> &xs, const std::vector<double> &ys,
                  const std::vector<double> &us, const std::vector<double> &vs,
                  double data_per_unit, Color c) {
    std::vector<Point> seg, heads;
    for (size_t i = 0; i < xs.size(); ++i) {
        const double X0 = px(xs[i]), Y0 = py(ys[i]);
        const double X1 = px(xs[i] + us[i] * data_per_unit), Y1 = py(ys[i] + vs[i] * data_per_unit);
        const double L = std::hypot(X1 - X0, Y1 - Y0);
        if (L < 1.0) continue;
        const double ux = (X1 - X0) / L, uy = (Y1 - Y0) / L, h = std::min(6.0, 0.4 * L);
        seg.insert(seg.end(), {{X0, Y0}, {X1 - ux * h * 0.5, Y1 - uy * h * 0.5}});
        heads.insert(heads.end(), {{X1, Y1},
                                   {X1 - ux * h - uy * h * 0.45, Y1 - uy * h + ux * h * 0.45},
                                   {X1 - ux * h + uy * h * 0.45, Y1 - uy * h - ux * h * 0.45}});
    }
    c_.clip(px0_, py0_, px1_, py1_);
    c_.segments(seg, c, 1.1f);
    c_.triangles(heads, c);
    c_.unclip();
}

void Axes::note(double X, double Y) {
    if (X >= px0_ && X <= px1_ && Y >= py0_ && Y <= py1_) drawn_.push_back({X, Y});
}

void Axes::reference_arrow(double value, double data_per_unit, const std::string &label, Color c) {
    const double L = std::fabs(px(x0_ + value * data_per_unit) - px(x0_));
    const double X0 = px0_ + 14, Y = py1_ - 16;
    c_.fill_rect(px0_ + 4, Y - 16, X0 + L + 16 + c_.text_width(label, 13) + 8, py1_ - 4,
                 {1, 1, 1, 0.85f});
    const double h = std::min(7.0, 0.4 * L);
    c_.segments({{X0, Y}, {X0 + L - h * 0.5, Y}}, c, 1.6f);
    c_.triangles({{X0 + L, Y}, {X0 + L - h, Y - h * 0.45}, {X0 + L - h, Y + h * 0.45}}, c);
    c_.text(X0 + L + 8, Y + 5, label, 13, kBlack);
}

void Axes::legend_glyph(double x, double y, const LegendEntry &e) {
    // x, y: the left end of the glyph's 26 px, on its centre line.
    if (e.mark == Mark::Line) {
        c_.segments({{x, y}, {x + 26, y}}, e.color, 3.0f);
        return;
    }
    const double s = 5, m = x + 13;
    if (e.mark == Mark::CrossWithBar) c_.segments({{x + 1, y}, {x + 25, y}}, e.color, 1.0f);
    c_.segments({{m - s, y - s}, {m + s, y + s}, {m - s, y + s}, {m + s, y - s}}, e.color, 2.0f);
}

void Axes::legend(const std::vector<LegendEntry> &entries) {
    const double fs = 13, row = 20;
    double w = 0;
    for (const auto &e : entries) w = std::max(w, c_.text_width(e.label, fs));
    const double bw = w + 44, bh = row * static_cast<double>(entries.size()) + 8;
    auto covered = [&](double cx, double cy) {
        size_t n = 0;
        for (const Point &p : drawn_)
            n += p.x >= cx - 4 && p.x <= cx + bw + 4 && p.y >= cy - 4 && p.y <= cy + bh + 4;
        return n;
    };
    const double mid = (px0_ + px1_ - bw) / 2;
    for (const auto &[cx, cy] :
         {std::pair{px1_ - bw - 8, py0_ + 8}, std::pair{px0_ + 8, py0_ + 8},
          std::pair{px1_ - bw - 8, py1_ - bh - 8}, std::pair{px0_ + 8, py1_ - bh - 8},
          std::pair{mid, py0_ + 8}, std::pair{mid, py1_ - bh - 8}}) {
        if (bw > px1_ - px0_ - 16 || bh > py1_ - py0_ - 16 || covered(cx, cy) > 0) continue;
        c_.fill_rect(cx, cy, cx + bw, cy + bh, {1, 1, 1, 0.85f});
        for (size_t i = 0; i < entries.size(); ++i) {
            const double y = cy + 14 + row * static_cast<double>(i);
            legend_glyph(cx + 6, y - 4, entries[i]);
            c_.text(cx + 38, y + 1, entries[i].label, fs, kBlack);
        }
        return;
    }
    // Every place inside covers data: rows above the plot, laid out from the
    // right edge leftwards so that the first entry reads first.
    std::vector<std::vector<size_t>> rows(1);
    double used = 0;
    for (size_t i = 0; i < entries.size(); ++i) {
        const double ew = 32 + c_.text_width(entries[i].label, fs) + 18;
        if (used + ew > px1_ - px0_ && !rows.back().empty()) rows.emplace_back(), used = 0;
        rows.back().push_back(i);
        used += ew;
    }
    const double lift = row * static_cast<double>(rows.size());
    for (size_t r = 0; r < rows.size(); ++r) {
        double rw = 0;
        for (size_t i : rows[r]) rw += 32 + c_.text_width(entries[i].label, fs) + 18;
        double x = px1_ - rw + 18;
        const double y = py0_ - 8 - row * static_cast<double>(rows.size() - 1 - r);
        for (size_t i : rows[r]) {
            legend_glyph(x, y - 5, entries[i]);
            c_.text(x + 32, y, entries[i].label, fs, kBlack);
            x += 32 + c_.text_width(entries[i].label, fs) + 18;
        }
    }
    if (title_ != SIZE_MAX) c_.move_text(title_, 0, -lift);
    title_lift_ += lift;
}

void colorbar(Canvas &c, double px0, double py0, double px1, double py1, double vmin, double vmax,
              const std::string &label) {
    const int n = 128;
    std::vector<Color> colors(n);
    for (int j = 0; j < n; ++j) colors[static_cast<size_t>(j)] = viridis(1.0 - (j + 0.5) / n);
    c.cells(px0, py0, px1, py1, 1, n, colors);
    c.polyline({{px0, py0}, {px1, py0}, {px1, py1}, {px0, py1}, {px0, py0}}, kBlack, 1.0f);
    Axes a(c, px0, py0, px1, py1, 0, 1, vmin, vmax);
    std::vector<double> t = nice_ticks(vmin, vmax, 5);
    const double step = t.size() > 1 ? t[1] - t[0] : 1.0;
    std::vector<Point> ticks;
    for (double v : t) {
        ticks.push_back({px1, a.py(v)});
        ticks.push_back({px1 + 5, a.py(v)});
        c.text(px1 + 8, a.py(v) + 5, tick_label(v, step), 13, kBlack);
    }
    c.segments(ticks, kBlack, 1.0f);
    c.text(px1 + 62, (py0 + py1) / 2, label, 15, kBlack, Anchor::Center, true);
}

} // namespace undertow::render
