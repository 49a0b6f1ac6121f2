#include <GL/gl.h>
#include <GL/osmesa.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "render/figure.hpp"

namespace undertow::render {

namespace {

// The font ships with Debian's fonts-dejavu-core; UNDERTOW_FONT overrides it.
const char *font_path() {
    const char *env = std::getenv("UNDERTOW_FONT");
    return env ? env : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

std::vector<uint32_t> utf8_codepoints(const std::string &s) {
    std::vector<uint32_t> out;
    for (size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        uint32_t cp = c;
        size_t len = 1;
        if (c >= 0xF0) {
            cp = c & 0x07u;
            len = 4;
        } else if (c >= 0xE0) {
            cp = c & 0x0Fu;
            len = 3;
        } else if (c >= 0xC0) {
            cp = c & 0x1Fu;
            len = 2;
        }
        for (size_t k = 1; k < len && i + k < s.size(); ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3Fu);
        out.push_back(cp);
        i += len;
    }
    return out;
}

struct TextItem {
    double x, y;
    std::string s;
    double size;
    Color c;
    Anchor anchor;
    bool vertical;
};

} // namespace

struct Canvas::Impl {
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> pixels;
    FT_Library ft = nullptr;
    FT_Face face = nullptr;
    std::vector<TextItem> texts;

    void make_current(int w, int h) {
        if (!OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, w, h))
            throw std::runtime_error("OSMesaMakeCurrent failed");
        OSMesaPixelStore(OSMESA_Y_UP, 0);
    }

    // Composites one string with its baseline origin at (x, y), in pixels.
    void draw_text(const TextItem &t, int w, int h) {
        FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(std::lround(t.size)));
        // Lay the string out horizontally into a coverage bitmap first, so a
        // vertical label is the same bitmap turned a quarter.
        const std::vector<uint32_t> cps = utf8_codepoints(t.s);
        const int ascent = static_cast<int>(face->size->metrics.ascender >> 6);
        const int descent = static_cast<int>(-(face->size->metrics.descender >> 6));
        int width = 0;
        for (uint32_t cp : cps)
            if (!FT_Load_Char(face, cp, FT_LOAD_DEFAULT))
                width += static_cast<int>(face->glyph->advance.x >> 6);
        const int bh = ascent + descent;
        if (width <= 0 || bh <= 0) return;
        std::vector<float> cov(static_cast<size_t>(width * bh), 0.0f);
        int pen = 0;
        for (uint32_t cp : cps) {
            if (FT_Load_Char(face, cp, FT_LOAD_RENDER)) continue;
            const FT_GlyphSlot g = face->glyph;
            for (unsigned r = 0; r < g->bitmap.rows; ++r)
                for (unsigned col = 0; col < g->bitmap.width; ++col) {
                    const int bx = pen + g->bitmap_left + static_cast<int>(col);
                    const int by = ascent - g->bitmap_top + static_cast<int>(r);
                    if (bx < 0 || by < 0 || bx >= width || by >= bh) continue;
                    float a =
                        g->bitmap.buffer[r * static_cast<unsigned>(g->bitmap.pitch) + col] / 255.0f;
                    float &dst = cov[static_cast<size_t>(by * width + bx)];
                    dst = std::max(dst, a);
                }
            pen += static_cast<int>(g->advance.x >> 6);
        }
        const double shift = t.anchor == Anchor::Left     ? 0.0
                             : t.anchor == Anchor::Center ? width / 2.0
                                                          : width;
        for (int by = 0; by < bh; ++by)
            for (int bx = 0; bx < width; ++bx) {
                const float a = cov[static_cast<size_t>(by * width + bx)] * t.c.a;
                if (a <= 0.0f) continue;
                int X, Y;
                if (!t.vertical) {
                    X = static_cast<int>(std::lround(t.x - shift)) + bx;
                    Y = static_cast<int>(std::lround(t.y)) - ascent + by;
                } else { // reads bottom to top, centred on (x, y) along y
                    X = static_cast<int>(std::lround(t.x)) - ascent + by;
                    Y = static_cast<int>(std::lround(t.y + shift)) - bx;
                }
                if (X < 0 || Y < 0 || X >= w || Y >= h) continue;
                unsigned char *p = &pixels[static_cast<size_t>((Y * w + X) * 4)];
                const float src[3] = {t.c.r, t.c.g, t.c.b};
                for (int k = 0; k < 3; ++k)
                    p[k] = static_cast<unsigned char>(
                        std::lround((1 - a) * p[k] + a * 255.0f * src[k]));
            }
    }
};

Canvas::Canvas(int width, int height) : impl_(std::make_unique<Impl>()), w_(width), h_(height) {
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
        throw std::runtime_error("canvas size out of range");
    impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    if (!impl_->ctx) throw std::runtime_error("OSMesaCreateContextExt failed");
    impl_->pixels.assign(static_cast<size_t>(width * height * 4), 255);
    impl_->make_current(width, height);
    if (FT_Init_FreeType(&impl_->ft) || FT_New_Face(impl_->ft, font_path(), 0, &impl_->face))
        throw std::runtime_error(std::string("cannot load font ") + font_path());
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, width, height, 0, -1, 1); // pixels, y down
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
}

Canvas::~Canvas() {
    if (impl_->face) FT_Done_Face(impl_->face);
    if (impl_->ft) FT_Done_FreeType(impl_->ft);
    if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

static void gl_color(Color c) { glColor4f(c.r, c.g, c.b, c.a); }

void Canvas::clear(Color c) {
    impl_->make_current(w_, h_);
    glClearColor(c.r, c.g, c.b, c.a);
    glClear(GL_COLOR_BUFFER_BIT);
}

void Canvas::fill_rect(double x0, double y0, double x1, double y1, Color c) {
    impl_->make_current(w_, h_);
    gl_color(c);
    glBegin(GL_QUADS);
    glVertex2d(x0, y0);
    glVertex2d(x1, y0);
    glVertex2d(x1, y1);
    glVertex2d(x0, y1);
    glEnd();
}

void Canvas::cells(double x0, double y0, double x1, double y1, int nx, int ny,
                   const std::vector<Color> &colors) {
    impl_->make_current(w_, h_);
    const double dx = (x1 - x0) / nx, dy = (y1 - y0) / ny;
    glBegin(GL_QUADS);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            gl_color(colors[static_cast<size_t>(j * nx + i)]);
            glVertex2d(x0 + i * dx, y0 + j * dy);
            glVertex2d(x0 + (i + 1) * dx, y0 + j * dy);
            glVertex2d(x0 + (i + 1) * dx, y0 + (j + 1) * dy);
            glVertex2d(x0 + i * dx, y0 + (j + 1) * dy);
        }
    glEnd();
}

void Canvas::polyline(const std::vector<Point> &pts, Color c, float width) {
    impl_->make_current(w_, h_);
    glLineWidth(width);
    gl_color(c);
    glBegin(GL_LINE_STRIP);
    for (const Point &p : pts) glVertex2d(p.x, p.y);
    glEnd();
}

void Canvas::segments(const std::vector<Point> &pairs, Color c, float width) {
    impl_->make_current(w_, h_);
    glLineWidth(width);
    gl_color(c);
    glBegin(GL_LINES);
    for (const Point &p : pairs) glVertex2d(p.x, p.y);
    glEnd();
}

void Canvas::triangles(const std::vector<Point> &corners, Color c) {
    impl_->make_current(w_, h_);
    gl_color(c);
    glBegin(GL_TRIANGLES);
    for (const Point &p : corners) glVertex2d(p.x, p.y);
    glEnd();
}

void Canvas::clip(double x0, double y0, double x1, double y1) {
    impl_->make_current(w_, h_);
    glEnable(GL_SCISSOR_TEST);
    glScissor(static_cast<GLint>(x0), static_cast<GLint>(h_ - y1), static_cast<GLsizei>(x1 - x0),
              static_cast<GLsizei>(y1 - y0));
}

void Canvas::unclip() {
    impl_->make_current(w_, h_);
    glDisable(GL_SCISSOR_TEST);
}

size_t Canvas::text(double x, double y, const std::string &s, double size_px, Color c,
                    Anchor anchor, bool vertical) {
    impl_->texts.push_back({x, y, s, size_px, c, anchor, vertical});
    return impl_->texts.size() - 1;
}

void Canvas::move_text(size_t handle, double dx, double dy) {
    if (handle >= impl_->texts.size()) return;
    impl_->texts[handle].x += dx;
    impl_->texts[handle].y += dy;
}

double Canvas::text_width(const std::string &s, double size_px) const {
    FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(std::lround(size_px)));
    double w = 0;
    for (uint32_t cp : utf8_codepoints(s))
        if (!FT_Load_Char(impl_->face, cp, FT_LOAD_DEFAULT))
            w += static_cast<double>(impl_->face->glyph->advance.x >> 6);
    return w;
}

void Canvas::save_png(const std::string &path) {
    impl_->make_current(w_, h_);
    glFinish();
    for (const TextItem &t : impl_->texts) impl_->draw_text(t, w_, h_);
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + path);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        std::fclose(f);
        throw std::runtime_error("libpng failed writing " + path);
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, static_cast<png_uint_32>(w_), static_cast<png_uint_32>(h_), 8,
                 PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < h_; ++y) {
        // Opaque output: alpha of the cleared canvas is whatever glClear set.
        std::vector<unsigned char> row(impl_->pixels.begin() + y * w_ * 4,
                                       impl_->pixels.begin() + (y + 1) * w_ * 4);
        for (int x = 0; x < w_; ++x) row[static_cast<size_t>(4 * x + 3)] = 255;
        png_write_row(png, row.data());
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    // The last buffer is written here: a full disk shows at close.
    if (std::fclose(f) != 0) throw std::runtime_error("write failed: " + path);
}

} // namespace undertow::render
