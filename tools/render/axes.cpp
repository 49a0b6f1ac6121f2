#include <algorithm>
#include <cmath>
#include <cstdio>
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

Axes::Axes(Canvas &canvas, double px0, double py0, double px1, double py1, double x0, double x1,
           double y0, double y1)
    : c_(canvas), px0_(px0), py0_(py0), px1_(px1), py1_(py1), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {}

void Axes::frame(const std::string &xlabel, const std::string &ylabel, const std::string &title) {
    const double fs = 14.0;
    c_.polyline({{px0_, py0_}, {px1_, py0_}, {px1_, py1_}, {px0_, py1_}, {px0_, py0_}}, kBlack,
                1.2f);
    std::vector<double> xt = nice_ticks(x0_, x1_),
                        yt = y_step_ > 0 ? ticks_every(y0_, y1_, y_step_) : nice_ticks(y0_, y1_);
    std::vector<Point> ticks;
    const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
    for (double v : xt) {
        ticks.push_back({px(v), py1_});
        ticks.push_back({px(v), py1_ + 6});
        c_.text(px(v), py1_ + 8 + fs, tick_label(v, xs), fs, kBlack, Anchor::Center);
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
    c_.text((px0_ + px1_) / 2, py0_ - 10, title, fs + 3, kBlack, Anchor::Center);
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

void Axes::legend(const std::vector<std::pair<std::string, Color>> &entries) {
    const double fs = 13, row = 20;
    double w = 0;
    for (const auto &e : entries) w = std::max(w, c_.text_width(e.first, fs));
    const double bw = w + 44, bh = row * static_cast<double>(entries.size()) + 8;
    // The four corners, top right first; the one over the fewest points wins.
    double x0 = px1_ - bw - 8, y0 = py0_ + 8;
    size_t fewest = SIZE_MAX;
    for (const auto &[cx, cy] :
         {std::pair{px1_ - bw - 8, py0_ + 8}, std::pair{px0_ + 8, py0_ + 8},
          std::pair{px1_ - bw - 8, py1_ - bh - 8}, std::pair{px0_ + 8, py1_ - bh - 8}}) {
        size_t covered = 0;
        for (const Point &p : drawn_)
            covered += p.x >= cx - 4 && p.x <= cx + bw + 4 && p.y >= cy - 4 && p.y <= cy + bh + 4;
        if (covered < fewest) fewest = covered, x0 = cx, y0 = cy;
    }
    c_.fill_rect(x0, y0, x0 + bw, y0 + bh, {1, 1, 1, 0.85f});
    for (size_t i = 0; i < entries.size(); ++i) {
        const double y = y0 + 14 + row * static_cast<double>(i);
        c_.segments({{x0 + 6, y - 4}, {x0 + 32, y - 4}}, entries[i].second, 3.0f);
        c_.text(x0 + 38, y + 1, entries[i].first, fs, kBlack);
    }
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
