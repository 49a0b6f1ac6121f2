// The renderer writes a real PNG with the plot and its labels in it.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "render/figure.hpp"

using namespace undertow::render;

namespace {

struct Image {
    int w = 0, h = 0;
    std::vector<unsigned char> rgba;
    const unsigned char *at(int x, int y) const {
        return &rgba[static_cast<size_t>((y * w + x) * 4)];
    }
};

Image read_png(const std::string &path) {
    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    Image out;
    if (!png_image_begin_read_from_file(&img, path.c_str())) return out;
    img.format = PNG_FORMAT_RGBA;
    out.w = static_cast<int>(img.width);
    out.h = static_cast<int>(img.height);
    out.rgba.resize(PNG_IMAGE_SIZE(img));
    png_image_finish_read(&img, nullptr, out.rgba.data(), 0, nullptr);
    return out;
}

} // namespace

TEST(Render, TicksAreRound) {
    std::vector<double> t = nice_ticks(-1000, 1000, 6);
    ASSERT_FALSE(t.empty());
    EXPECT_EQ(t.front(), -1000.0);
    EXPECT_EQ(t.back(), 1000.0);
    EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
    EXPECT_EQ(tick_label(500, 250), "500");
}

TEST(Render, FigureWithHeatmapLineAndLabelsIsWrittenAsPng) {
    const std::string path =
        (std::filesystem::temp_directory_path() / "undertow_render_test.png").string();
    {
        Canvas c(400, 300);
        c.clear(kWhite);
        Axes ax(c, 60, 30, 340, 250, 0, 10, 0, 1);
        std::vector<double> v(20 * 10);
        for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>(i % 20) / 19.0;
        ax.heatmap(20, 10, v, 0, 1);
        ax.line({0, 10}, {0, 1}, kRed, 3.0f);
        ax.frame("time [s]", "speed [m/s]", "test");
        c.save_png(path);
    }
    Image img = read_png(path);
    ASSERT_EQ(img.w, 400);
    ASSERT_EQ(img.h, 300);
    // Left of the heatmap is dark (viridis 0), right is yellow (viridis 1).
    const unsigned char *left = img.at(65, 140), *right = img.at(335, 140);
    EXPECT_LT(left[0] + left[1] + left[2], 250);
    EXPECT_GT(right[0] + right[1], 400);
    // The x label below the axes has dark text pixels on white.
    int dark = 0;
    for (int y = 260; y < 300; ++y)
        for (int x = 150; x < 250; ++x)
            if (img.at(x, y)[0] < 100) ++dark;
    EXPECT_GT(dark, 20);
    std::filesystem::remove(path);
}

TEST(Render, APhaseCrossingTheWrapIsUnwrappedIntoOneCurve) {
    const std::vector<double> wrapped{170, 178, -176, -168, -179, 175, 160};
    const std::vector<double> u = unwrap_degrees(wrapped);
    const std::vector<double> expected{170, 178, 184, 192, 181, 175, 160};
    ASSERT_EQ(u.size(), expected.size());
    for (size_t i = 0; i < u.size(); ++i) EXPECT_DOUBLE_EQ(u[i], expected[i]) << i;
}

TEST(Render, DatesAreLabelledInUtc) {
    EXPECT_EQ(utc_date_label(1483228800.0, false), "2017-01-01");
    EXPECT_EQ(utc_date_label(1483228800.0 + 18 * 3600, true), "01-01 18:00");
}

// Where every corner of the plot holds data, the legend goes above the plot
// and leaves the data uncovered; with a free corner it stays inside.
TEST(Render, ALegendNeverCoversTheData) {
    const std::string path =
        (std::filesystem::temp_directory_path() / "undertow_legend_test.png").string();
    auto draw = [&](bool fill_every_corner) {
        Canvas c(500, 360);
        c.clear(kWhite);
        Axes ax(c, 60, 80, 460, 300, 0, 1, 0, 1);
        std::vector<double> xs, ys;
        for (int i = 0; i <= 400; ++i) {
            const double x = i / 400.0;
            xs.push_back(x), ys.push_back(fill_every_corner ? (i % 2 ? 0.98 : 0.02) : 0.5);
        }
        ax.line(xs, ys, kBlue, 2.0f);
        ax.frame("x", "y", "title");
        ax.legend({{"a long legend label", kRed}, {"crosses", kRed, Mark::Cross}});
        c.save_png(path);
        const Image img = read_png(path);
        int red_inside = 0, red_above = 0;
        for (int y = 0; y < img.h; ++y)
            for (int x = 0; x < img.w; ++x) {
                const unsigned char *p = img.at(x, y);
                if (p[0] > 180 && p[1] < 80 && p[2] < 80) (y < 80 ? red_above : red_inside) += 1;
            }
        return std::pair{red_inside, red_above};
    };
    const auto [in_free, above_free] = draw(false);
    EXPECT_GT(in_free, 20);
    EXPECT_EQ(above_free, 0);
    const auto [in_full, above_full] = draw(true);
    EXPECT_EQ(in_full, 0);
    EXPECT_GT(above_full, 20);
    std::filesystem::remove(path);
}
