#include "render/texture_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace simloc::render {
namespace {

using Rgb = Eigen::Vector3f;

uint32_t Hash(uint32_t x) {
  // Integer finaliser (lowbias32): well mixed, cheap, and fully specified.
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
uint32_t Hash(uint32_t a, uint32_t b, uint32_t c) { return Hash(a ^ Hash(b ^ Hash(c + 0x9e3779b9U))); }
float Unit(uint32_t h) { return static_cast<float>(h >> 8) * (1.0f / 16777216.0f); }  // [0, 1)

// Deterministic stream of numbers for placing shapes.
class Stream {
 public:
  explicit Stream(uint32_t seed) : state_(Hash(seed ^ 0xa511e9b3U)) {}
  float Uniform() { return Unit(Hash(state_++ * 0x9e3779b9U + 0x632be5abU)); }
  float Uniform(float lo, float hi) { return lo + (hi - lo) * Uniform(); }
  int Int(int lo, int hi) { return std::min(hi, lo + static_cast<int>(Uniform() * (hi - lo + 1))); }

 private:
  uint32_t state_;
};

// Periodic value noise: a lattice of period_x by period_y cells over the unit square, smooth interpolation.
float ValueNoise(float x, float y, int period_x, int period_y, uint32_t seed) {
  const float fx = x * period_x, fy = y * period_y;
  const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
  const float tx = fx - ix, ty = fy - iy;
  auto lattice = [&](int i, int j) {
    const uint32_t a = static_cast<uint32_t>(((i % period_x) + period_x) % period_x);
    const uint32_t b = static_cast<uint32_t>(((j % period_y) + period_y) % period_y);
    return Unit(Hash(a, b, seed));
  };
  const float sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const float a = lattice(ix, iy) + sx * (lattice(ix + 1, iy) - lattice(ix, iy));
  const float b = lattice(ix, iy + 1) + sx * (lattice(ix + 1, iy + 1) - lattice(ix, iy + 1));
  return a + sy * (b - a);
}

// Fractal sum of octaves, periods doubling from the base periods; result roughly in [0, 1]. Unequal periods
// stretch the pattern (bark furrows, brushed metal) and stay tileable.
float Fbm(float x, float y, int period_x, int period_y, int octaves, uint32_t seed) {
  float sum = 0, amp = 0.5f, norm = 0;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * ValueNoise(x, y, period_x << o, period_y << o, seed + 7919u * o);
    norm += amp;
    amp *= 0.5f;
  }
  return sum / norm;
}
float Fbm(float x, float y, int period, int octaves, uint32_t seed) { return Fbm(x, y, period, period, octaves, seed); }

Rgb Mix(const Rgb& a, const Rgb& b, float t) { return a + (b - a) * t; }
float Clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }
float SmoothStep(float e0, float e1, float x) {
  const float t = Clamp01((x - e0) / (e1 - e0));
  return t * t * (3 - 2 * t);
}

class Canvas {
 public:
  explicit Canvas(int size) : size_(size), pixels_(static_cast<std::size_t>(size) * size, Rgb::Zero()) {}
  int size() const { return size_; }
  Rgb& at(int x, int y) { return pixels_[static_cast<std::size_t>(y) * size_ + x]; }
  template <typename F>
  void Fill(F&& f) {
    for (int y = 0; y < size_; ++y) {
      for (int x = 0; x < size_; ++x) at(x, y) = f((x + 0.5f) / size_, (y + 0.5f) / size_, x, y);
    }
  }
  TextureImage ToImage() const {
    TextureImage img;
    img.width_px = img.height_px = size_;
    img.rgb.resize(pixels_.size() * 3);
    for (std::size_t i = 0; i < pixels_.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        img.rgb[i * 3 + c] = static_cast<uint8_t>(std::lround(Clamp01(pixels_[i][c]) * 255.0f));
      }
    }
    return img;
  }

 private:
  int size_;
  std::vector<Rgb> pixels_;
};

void Brick(Canvas& cv, uint32_t seed) {
  constexpr int kRows = 8;
  constexpr int kColumns = 4;
  const float mortar = 0.06f;
  cv.Fill([&](float x, float y, int, int) -> Rgb {
    const float row_f = y * kRows;
    const int row = static_cast<int>(row_f);
    const float shifted = x * kColumns + (row % 2 ? 0.5f : 0.0f);
    const int col = static_cast<int>(std::floor(shifted)) % kColumns;
    const float bx = shifted - std::floor(shifted), by = row_f - row;
    const float edge = std::min({bx * 2.0f, (1 - bx) * 2.0f, by, 1 - by});  // in brick heights
    const float brick_tone = Unit(Hash(static_cast<uint32_t>(row), static_cast<uint32_t>(col), seed));
    const Rgb brick = Mix(Rgb(0.55f, 0.22f, 0.15f), Rgb(0.72f, 0.36f, 0.24f), brick_tone);
    const float grain = Fbm(x, y, 16, 4, seed + 11) - 0.5f;
    const Rgb mortar_color = Rgb(0.72f, 0.70f, 0.66f) * (0.9f + 0.2f * grain);
    const float m = SmoothStep(mortar * 0.6f, mortar, edge);
    return Mix(mortar_color, brick * (0.85f + 0.4f * grain), m);
  });
}

void Concrete(Canvas& cv, uint32_t seed) {
  cv.Fill([&](float x, float y, int px, int py) -> Rgb {
    const float base = Fbm(x, y, 4, 5, seed);
    const float fine = Unit(Hash(static_cast<uint32_t>(px), static_cast<uint32_t>(py), seed + 3)) - 0.5f;
    const float pit = Fbm(x, y, 32, 2, seed + 5) > 0.78f ? -0.12f : 0.0f;
    const float v = 0.55f + 0.25f * (base - 0.5f) + 0.06f * fine + pit;
    return Rgb(v, v * 0.99f, v * 0.96f);
  });
}

void Bark(Canvas& cv, uint32_t seed) {
  cv.Fill([&](float x, float y, int, int) -> Rgb {
    // Stretched noise: furrows run along the trunk (texture v).
    const float ridges = Fbm(x, y, 16, 2, 4, seed);
    const float furrow = SmoothStep(0.35f, 0.6f, ridges);
    const float detail = Fbm(x, y, 32, 3, seed + 9);
    const Rgb dark(0.16f, 0.11f, 0.07f), light(0.45f, 0.36f, 0.27f);
    return Mix(dark, light, furrow) * (0.8f + 0.4f * detail);
  });
}

void Foliage(Canvas& cv, uint32_t seed) {
  cv.Fill([&](float x, float y, int, int) -> Rgb {
    const float clumps = Fbm(x, y, 8, 5, seed);
    const float leaves = Fbm(x, y, 64, 2, seed + 17);
    const float light = SmoothStep(0.3f, 0.75f, clumps * 0.6f + leaves * 0.4f);
    const float hue = Fbm(x, y, 4, 2, seed + 23);
    const Rgb deep(0.05f, 0.16f, 0.04f);
    const Rgb lit = Mix(Rgb(0.25f, 0.5f, 0.12f), Rgb(0.45f, 0.58f, 0.16f), hue);
    return Mix(deep, lit, light);
  });
}

void Grass(Canvas& cv, uint32_t seed) {
  cv.Fill([&](float x, float y, int px, int py) -> Rgb {
    const float patches = Fbm(x, y, 4, 4, seed);
    const float blades = Fbm(x, y, 128, 32, 1, seed + 3);
    const float fine = Unit(Hash(static_cast<uint32_t>(px), static_cast<uint32_t>(py), seed + 7));
    const Rgb green = Mix(Rgb(0.18f, 0.38f, 0.10f), Rgb(0.32f, 0.50f, 0.14f), blades);
    const Rgb dry(0.52f, 0.50f, 0.26f);
    return Mix(green, dry, SmoothStep(0.6f, 0.8f, patches) * 0.6f) * (0.85f + 0.3f * fine);
  });
}

void Asphalt(Canvas& cv, uint32_t seed) {
  cv.Fill([&](float x, float y, int px, int py) -> Rgb {
    const float base = Fbm(x, y, 8, 4, seed);
    const uint32_t h = Hash(static_cast<uint32_t>(px), static_cast<uint32_t>(py), seed + 1);
    const float grain = Unit(h);
    float v = 0.22f + 0.08f * (base - 0.5f) + 0.08f * (grain - 0.5f);
    if (grain > 0.985f) v += 0.1f;  // light aggregate stones
    if (Fbm(x, y, 16, 3, seed + 2) > 0.72f) v *= 0.8f;  // patched / stained areas
    return Rgb(v, v, v * 1.02f);
  });
}

void Wood(Canvas& cv, uint32_t seed) {
  constexpr int kPlanks = 4;
  cv.Fill([&](float x, float y, int, int) -> Rgb {
    const int plank = static_cast<int>(y * kPlanks);
    const float offset = Unit(Hash(static_cast<uint32_t>(plank), 0u, seed)) * 40.0f;
    const float warp = Fbm(x, y, 4, 3, seed + plank) * 6.0f;
    const float rings = 0.5f + 0.5f * std::sin((y * kPlanks * 7.0f + warp + offset) * 6.2831853f * 0.5f +
                                               std::sin(x * 6.2831853f) * 1.5f);
    const float tone = Unit(Hash(static_cast<uint32_t>(plank), 1u, seed));
    const Rgb a = Mix(Rgb(0.45f, 0.28f, 0.14f), Rgb(0.6f, 0.4f, 0.22f), tone);
    Rgb c = Mix(a, a * 0.7f, rings * rings);
    const float gap = y * kPlanks - plank;
    if (gap < 0.03f || gap > 0.97f) c *= 0.45f;
    return c;
  });
}

void Carpet(Canvas& cv, uint32_t seed) {
  cv.Fill([&](float x, float y, int px, int py) -> Rgb {
    // Loop pile: fine per-fibre speckle on a tight weave, with only a faint large-scale mottle.
    const float fibre = Unit(Hash(static_cast<uint32_t>(px), static_cast<uint32_t>(py), seed));
    const float tufts = Fbm(x, y, 64, 2, seed + 2);
    const float mottle = Fbm(x, y, 4, 3, seed + 1);
    const bool weave = ((px / 2) + (py / 2)) % 2 == 0;
    const Rgb base = Mix(Rgb(0.26f, 0.29f, 0.38f), Rgb(0.30f, 0.32f, 0.40f), mottle);
    return base * (0.7f + 0.25f * fibre + 0.3f * tufts + (weave ? 0.06f : -0.06f));
  });
}

void PaintedWall(Canvas& cv, uint32_t seed) {
  cv.Fill([&](float x, float y, int px, int py) -> Rgb {
    const float broad = Fbm(x, y, 2, 4, seed);
    const float roller = Fbm(x, y, 64, 2, seed + 4);
    const float fine = Unit(Hash(static_cast<uint32_t>(px), static_cast<uint32_t>(py), seed + 2)) - 0.5f;
    const float v = 0.86f + 0.06f * (broad - 0.5f) + 0.03f * (roller - 0.5f) + 0.015f * fine;
    return Rgb(v, v * 0.98f, v * 0.93f);
  });
}

void Metal(Canvas& cv, uint32_t seed) {
  cv.Fill([&](float x, float y, int, int) -> Rgb {
    // Brushed: streaks along u, many times finer across than along.
    const float streaks = Fbm(x, y, 4, 128, 2, seed + 2);
    const float blotch = Fbm(x, y, 4, 3, seed + 3);
    const float v = 0.55f + 0.2f * (streaks - 0.5f) + 0.1f * (blotch - 0.5f);
    return Rgb(v * 0.96f, v, v * 1.05f);
  });
}

void Tile(Canvas& cv, uint32_t seed) {
  constexpr int kTiles = 4;
  cv.Fill([&](float x, float y, int, int) -> Rgb {
    const int tx = static_cast<int>(x * kTiles), ty = static_cast<int>(y * kTiles);
    const float fx = x * kTiles - tx, fy = y * kTiles - ty;
    const float edge = std::min({fx, 1 - fx, fy, 1 - fy});
    const float tone = Unit(Hash(static_cast<uint32_t>(tx), static_cast<uint32_t>(ty), seed));
    const float speck = Fbm(x, y, 32, 3, seed + 1);
    const Rgb tile = Mix(Rgb(0.78f, 0.78f, 0.74f), Rgb(0.88f, 0.86f, 0.8f), tone) * (0.92f + 0.12f * speck);
    const Rgb grout(0.45f, 0.44f, 0.42f);
    return Mix(grout, tile, SmoothStep(0.015f, 0.03f, edge));
  });
}

// A picture: gradient background, large and small shapes, and blocks of glyph-like marks, all from the seed.
void Poster(Canvas& cv, uint32_t seed) {
  Stream rnd(seed);
  auto random_color = [&] {
    // Saturated or dark/light colours, so shapes contrast with each other.
    const float h = rnd.Uniform() * 6.0f, s = rnd.Uniform(0.5f, 1.0f), v = rnd.Uniform(0.25f, 1.0f);
    const int i = static_cast<int>(h) % 6;
    const float f = h - std::floor(h);
    const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (i) {
      case 0: return Rgb(v, t, p);
      case 1: return Rgb(q, v, p);
      case 2: return Rgb(p, v, t);
      case 3: return Rgb(p, q, v);
      case 4: return Rgb(t, p, v);
      default: return Rgb(v, p, q);
    }
  };
  const int n = cv.size();
  const Rgb c0 = random_color(), c1 = random_color();
  const float angle = rnd.Uniform(0.0f, 6.2831853f);
  const float gx = std::cos(angle), gy = std::sin(angle);
  cv.Fill([&](float x, float y, int, int) -> Rgb { return Mix(c0, c1, Clamp01(0.5f + (x - 0.5f) * gx + (y - 0.5f) * gy)); });

  auto paint = [&](int x0, int y0, int x1, int y1, auto&& inside, const Rgb& color) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, n - 1);
    y1 = std::min(y1, n - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (inside(x + 0.5f, y + 0.5f)) cv.at(x, y) = color;
      }
    }
  };
  const int shapes = rnd.Int(14, 24);
  for (int s = 0; s < shapes; ++s) {
    const int kind = rnd.Int(0, 3);
    const float cx = rnd.Uniform(0, n), cy = rnd.Uniform(0, n);
    const float r = rnd.Uniform(0.03f, 0.2f) * n;
    const Rgb color = random_color();
    switch (kind) {
      case 0: {  // rectangle
        const float hw = r, hh = r * rnd.Uniform(0.3f, 1.5f);
        paint(static_cast<int>(cx - hw), static_cast<int>(cy - hh), static_cast<int>(cx + hw),
              static_cast<int>(cy + hh), [](float, float) { return true; }, color);
        break;
      }
      case 1:  // disc
        paint(static_cast<int>(cx - r), static_cast<int>(cy - r), static_cast<int>(cx + r), static_cast<int>(cy + r),
              [&](float x, float y) { return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r; }, color);
        break;
      case 2: {  // ring
        const float inner = r * rnd.Uniform(0.4f, 0.8f);
        paint(static_cast<int>(cx - r), static_cast<int>(cy - r), static_cast<int>(cx + r), static_cast<int>(cy + r),
              [&](float x, float y) {
                const float d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
                return d2 <= r * r && d2 >= inner * inner;
              },
              color);
        break;
      }
      default: {  // triangle
        std::array<float, 6> v;
        for (int k = 0; k < 3; ++k) {
          const float a = rnd.Uniform(0.0f, 6.2831853f);
          v[2 * k] = cx + r * std::cos(a);
          v[2 * k + 1] = cy + r * std::sin(a);
        }
        auto edge = [](float ax, float ay, float bx, float by, float px, float py) {
          return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
        };
        paint(static_cast<int>(cx - r), static_cast<int>(cy - r), static_cast<int>(cx + r), static_cast<int>(cy + r),
              [&](float x, float y) {
                const float e0 = edge(v[0], v[1], v[2], v[3], x, y), e1 = edge(v[2], v[3], v[4], v[5], x, y),
                            e2 = edge(v[4], v[5], v[0], v[1], x, y);
                return (e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0);
              },
              color);
      }
    }
  }
  // Text-like blocks: lines of 5x7 glyphs drawn from a hashed bitmap per glyph, on a plain panel.
  const int blocks = rnd.Int(2, 4);
  for (int b = 0; b < blocks; ++b) {
    const int cell = std::max(1, static_cast<int>(rnd.Uniform(0.006f, 0.012f) * n));  // pixels per glyph dot
    const int cols = rnd.Int(6, 14), lines = rnd.Int(2, 5);
    const int glyph_w = 6 * cell, glyph_h = 9 * cell;
    const int x0 = rnd.Int(0, std::max(0, n - cols * glyph_w)), y0 = rnd.Int(0, std::max(0, n - lines * glyph_h));
    const Rgb ink = rnd.Uniform() < 0.5f ? Rgb(0.05f, 0.05f, 0.05f) : Rgb(0.97f, 0.97f, 0.95f);
    const Rgb panel = ink.x() < 0.5f ? Rgb(0.95f, 0.94f, 0.88f) : Rgb(0.1f, 0.12f, 0.2f);
    paint(x0 - cell, y0 - cell, x0 + cols * glyph_w + cell, y0 + lines * glyph_h + cell,
          [](float, float) { return true; }, panel);
    for (int line = 0; line < lines; ++line) {
      for (int g = 0; g < cols; ++g) {
        const uint32_t glyph = Hash(seed, static_cast<uint32_t>(b * 1000 + line * 100 + g), 77u) % 40u;
        if (glyph < 4) continue;  // spaces between words
        for (int gy = 0; gy < 7; ++gy) {
          for (int gx = 0; gx < 5; ++gx) {
            if ((Hash(glyph, static_cast<uint32_t>(gy * 5 + gx), seed % 7u) & 3u) != 0u) continue;
            const int px = x0 + g * glyph_w + gx * cell, py = y0 + line * glyph_h + gy * cell;
            paint(px, py, px + cell - 1, py + cell - 1, [](float, float) { return true; }, ink);
          }
        }
      }
    }
  }
  // Frame.
  const int frame = std::max(2, n / 64);
  const Rgb frame_color = random_color() * 0.4f;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      if (x < frame || y < frame || x >= n - frame || y >= n - frame) cv.at(x, y) = frame_color;
    }
  }
}


// Glyph-like marks: lines of 5x7 dot glyphs from a hashed bitmap, `cell` pixels per dot, from (x0, y0).
void Glyphs(Canvas& cv, int x0, int y0, int cols, int lines, int cell, const Rgb& ink, uint32_t seed) {
  const int n = cv.size();
  for (int line = 0; line < lines; ++line) {
    for (int g = 0; g < cols; ++g) {
      const uint32_t glyph = Hash(seed, static_cast<uint32_t>(line * 100 + g), 91u) % 40u;
      if (glyph < 5) continue;  // spaces
      for (int gy = 0; gy < 7; ++gy) {
        for (int gx = 0; gx < 5; ++gx) {
          if ((Hash(glyph, static_cast<uint32_t>(gy * 5 + gx), 3u) & 3u) != 0u) continue;
          const int px = x0 + g * 6 * cell + gx * cell, py = y0 + line * 9 * cell + gy * cell;
          for (int y = py; y < std::min(n, py + cell); ++y)
            for (int x = px; x < std::min(n, px + cell); ++x)
              if (x >= 0 && y >= 0) cv.at(x, y) = ink;
        }
      }
    }
  }
}

void FillRect(Canvas& cv, int x0, int y0, int x1, int y1, const Rgb& c) {
  const int n = cv.size();
  for (int y = std::max(0, y0); y <= std::min(n - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(n - 1, x1); ++x) cv.at(x, y) = c;
}

Rgb HsvColor(float h, float s, float v) {
  h = (h - std::floor(h)) * 6.0f;
  const int i = static_cast<int>(h) % 6;
  const float f = h - std::floor(h);
  const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i) {
    case 0: return Rgb(v, t, p);
    case 1: return Rgb(q, v, p);
    case 2: return Rgb(p, v, t);
    case 3: return Rgb(p, q, v);
    case 4: return Rgb(t, p, v);
    default: return Rgb(v, p, q);
  }
}

// A row of book spines (binders: wider, with a label window and a finger hole), standing on the bottom edge,
// in front of the dark back of the shelf; u runs along the row, v down.
void Spines(Canvas& cv, uint32_t seed, bool binders) {
  Stream rnd(seed);
  const int n = cv.size();
  cv.Fill([&](float, float y, int, int) -> Rgb { return Rgb(0.06f, 0.05f, 0.04f) * (0.6f + 0.4f * y); });
  int x = rnd.Int(0, n / 40);
  while (x < n) {
    const int w = binders ? rnd.Int(n / 14, n / 10) : rnd.Int(n / 60, n / 22);
    const int h = binders ? n - rnd.Int(0, n / 30) : static_cast<int>(n * rnd.Uniform(0.6f, 0.98f));
    const Rgb c = HsvColor(rnd.Uniform(), rnd.Uniform(0.3f, 0.9f), rnd.Uniform(0.25f, 0.9f));
    const int x1 = std::min(n - 1, x + w - 1);
    FillRect(cv, x, n - h, x1, n - 1, c);
    FillRect(cv, x1, n - h, x1, n - 1, c * 0.5f);  // gap between spines
    if (binders) {
      const int lx0 = x + w / 5, lx1 = x + w - w / 5;
      FillRect(cv, lx0, n - h + h / 8, lx1, n - h + h / 3, Rgb(0.93f, 0.92f, 0.86f));
      Glyphs(cv, lx0 + 2, n - h + h / 8 + 3, std::max(1, (lx1 - lx0) / 8), 2, 1, Rgb(0.1f, 0.1f, 0.1f),
             Hash(seed, static_cast<uint32_t>(x), 5u));
      const int cx = x + w / 2, cy = n - h / 4, r = std::max(2, w / 7);
      for (int yy = cy - r; yy <= cy + r; ++yy)
        for (int xx = cx - r; xx <= cx + r; ++xx)
          if (xx >= 0 && xx < n && yy >= 0 && yy < n && (xx - cx) * (xx - cx) + (yy - cy) * (yy - cy) <= r * r)
            cv.at(xx, yy) = Rgb(0.05f, 0.05f, 0.05f);
    } else {
      // Title bands and a few letters along the spine.
      const Rgb band = rnd.Uniform() < 0.5f ? Rgb(0.9f, 0.85f, 0.6f) : c * 0.35f;
      const int by = n - h + static_cast<int>(h * rnd.Uniform(0.08f, 0.2f));
      FillRect(cv, x + 1, by, x1 - 1, by + std::max(1, n / 120), band);
      FillRect(cv, x + 1, n - n / 12, x1 - 1, n - n / 12 + std::max(1, n / 160), band);
      if (w >= 10) Glyphs(cv, x + w / 2 - 3, by + n / 40, 1, std::max(1, h / 40), 1, band, Hash(seed, static_cast<uint32_t>(x), 9u));
    }
    x += w + (rnd.Uniform() < 0.08f ? rnd.Int(n / 30, n / 10) : 0);
  }
}

// A whiteboard: off-white with faint smudges, handwritten-looking lines, boxes and arrows in marker colours.
void Whiteboard(Canvas& cv, uint32_t seed) {
  Stream rnd(seed);
  const int n = cv.size();
  cv.Fill([&](float x, float y, int, int) -> Rgb {
    const float smudge = Fbm(x, y, 4, 3, seed);
    return Rgb(0.95f, 0.95f, 0.96f) * (0.96f + 0.05f * smudge);
  });
  const Rgb inks[3] = {Rgb(0.1f, 0.15f, 0.55f), Rgb(0.7f, 0.1f, 0.1f), Rgb(0.05f, 0.05f, 0.05f)};
  const int items = rnd.Int(6, 10);
  for (int i = 0; i < items; ++i) {
    const Rgb ink = inks[rnd.Int(0, 2)];
    const int x0 = rnd.Int(n / 20, n * 3 / 4), y0 = rnd.Int(n / 20, n * 3 / 4);
    if (rnd.Uniform() < 0.6f) {
      Glyphs(cv, x0, y0, rnd.Int(4, 12), rnd.Int(1, 4), std::max(1, n / 200), ink, Hash(seed, static_cast<uint32_t>(i), 1u));
    } else {
      const int w = rnd.Int(n / 10, n / 4), h = rnd.Int(n / 12, n / 5), t = std::max(1, n / 250);
      FillRect(cv, x0, y0, x0 + w, y0 + t, ink);
      FillRect(cv, x0, y0 + h, x0 + w, y0 + h + t, ink);
      FillRect(cv, x0, y0, x0 + t, y0 + h, ink);
      FillRect(cv, x0 + w, y0, x0 + w + t, y0 + h, ink);
    }
  }
}

// A computer screen: desktop colour, a task bar and overlapping windows with title bars and text.
void Screen(Canvas& cv, uint32_t seed) {
  Stream rnd(seed);
  const int n = cv.size();
  const Rgb desk = HsvColor(rnd.Uniform(), rnd.Uniform(0.3f, 0.7f), rnd.Uniform(0.3f, 0.6f));
  cv.Fill([&](float x, float y, int, int) -> Rgb { return desk * (0.8f + 0.3f * (x + y) * 0.5f); });
  FillRect(cv, 0, n - n / 16, n - 1, n - 1, Rgb(0.15f, 0.15f, 0.18f));
  for (int i = 0; i < 6; ++i) FillRect(cv, n / 40 + i * n / 14, n - n / 20, n / 40 + i * n / 14 + n / 24, n - n / 90, HsvColor(rnd.Uniform(), 0.6f, 0.8f));
  const int windows = rnd.Int(1, 3);
  for (int w = 0; w < windows; ++w) {
    const int x0 = rnd.Int(0, n / 3), y0 = rnd.Int(0, n / 3);
    const int x1 = x0 + rnd.Int(n / 2, n * 2 / 3), y1 = y0 + rnd.Int(n / 2, n * 2 / 3);
    const bool dark = rnd.Uniform() < 0.4f;
    FillRect(cv, x0, y0, x1, y1, dark ? Rgb(0.12f, 0.13f, 0.15f) : Rgb(0.96f, 0.96f, 0.96f));
    FillRect(cv, x0, y0, x1, y0 + n / 24, HsvColor(rnd.Uniform(), 0.5f, 0.7f));
    Glyphs(cv, x0 + n / 40, y0 + n / 14, (x1 - x0) / (6 * std::max(1, n / 160)) - 2, (y1 - y0) / (9 * std::max(1, n / 160)) - 2,
           std::max(1, n / 160), dark ? Rgb(0.6f, 0.9f, 0.6f) : Rgb(0.15f, 0.15f, 0.2f), Hash(seed, static_cast<uint32_t>(w), 2u));
  }
}

// A keyboard seen from above: dark case, rows of lighter keys with legends.
void Keyboard(Canvas& cv, uint32_t seed) {
  const int n = cv.size();
  cv.Fill([&](float, float, int, int) -> Rgb { return Rgb(0.08f, 0.08f, 0.09f); });
  const int rows = 5, cols = 15;
  const int kw = n / (cols + 1), kh = n / (rows + 1);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int x0 = kw / 2 + c * kw + (r % 2) * kw / 4, y0 = kh / 2 + r * kh;
      FillRect(cv, x0 + 2, y0 + 2, x0 + kw - 3, y0 + kh - 3, Rgb(0.32f, 0.32f, 0.34f));
      Glyphs(cv, x0 + kw / 3, y0 + kh / 3, 1, 1, std::max(1, n / 300), Rgb(0.85f, 0.85f, 0.85f),
             Hash(seed, static_cast<uint32_t>(r * cols + c), 4u));
    }
  }
}

// The view out of a window: sky with clouds, a row of buildings with window grids across the street, trees.
void WindowView(Canvas& cv, uint32_t seed) {
  Stream rnd(seed);
  const int n = cv.size();
  const int horizon = n * 2 / 5 + rnd.Int(-n / 20, n / 20);
  cv.Fill([&](float x, float y, int, int py) -> Rgb {
    if (py < horizon) {
      const float cloud = SmoothStep(0.5f, 0.75f, Fbm(x, y * 2.0f, 4, 4, seed));
      return Mix(Mix(Rgb(0.45f, 0.62f, 0.9f), Rgb(0.78f, 0.86f, 0.95f), y * 2.0f), Rgb(0.97f, 0.97f, 0.97f), cloud);
    }
    const float g = Fbm(x, y, 16, 3, seed + 1);
    return Rgb(0.3f, 0.42f, 0.2f) * (0.8f + 0.4f * g);  // lawn below the buildings
  });
  int x = 0;
  while (x < n) {
    const int w = rnd.Int(n / 6, n / 3), h = rnd.Int(n / 5, n / 2);
    const Rgb wall = HsvColor(rnd.Uniform(0.0f, 0.15f), rnd.Uniform(0.1f, 0.5f), rnd.Uniform(0.45f, 0.9f));
    const int top = horizon + n / 8 - h;
    FillRect(cv, x, top, x + w - 1, horizon + n / 8, wall);
    const int fw = std::max(2, w / rnd.Int(5, 9)), fh = std::max(2, n / 30);
    for (int wy = top + fh; wy + fh < horizon + n / 8 - fh; wy += 2 * fh)
      for (int wx = x + fw / 2; wx + fw < x + w; wx += 2 * fw)
        FillRect(cv, wx, wy, wx + fw - 1, wy + fh - 1, rnd.Uniform() < 0.2f ? Rgb(0.9f, 0.85f, 0.6f) : Rgb(0.2f, 0.25f, 0.32f));
    x += w + rnd.Int(0, n / 20);
  }
  const int trees = rnd.Int(2, 5);
  for (int t = 0; t < trees; ++t) {
    const int cx = rnd.Int(0, n - 1), cy = horizon + n / 6 + rnd.Int(0, n / 10), r = rnd.Int(n / 14, n / 7);
    FillRect(cv, cx - r / 8, cy, cx + r / 8, n - 1, Rgb(0.25f, 0.17f, 0.1f));
    for (int yy = cy - r; yy <= cy + r; ++yy)
      for (int xx = cx - r; xx <= cx + r; ++xx)
        if (xx >= 0 && xx < n && yy >= 0 && yy < n && (xx - cx) * (xx - cx) + (yy - cy) * (yy - cy) <= r * r)
          cv.at(xx, yy) = Rgb(0.12f, 0.3f, 0.08f) * (0.7f + 0.6f * Fbm((xx + 0.5f) / n, (yy + 0.5f) / n, 32, 2, seed + 7));
  }
}

// A sign: a coloured plate with a border, a pictogram-like block and a line of large glyphs; the seed picks
// the colour scheme (green exit, blue room plate, red fire point, white notice).
void Sign(Canvas& cv, uint32_t seed) {
  Stream rnd(seed);
  const int n = cv.size();
  const Rgb schemes[4][2] = {{Rgb(0.05f, 0.55f, 0.2f), Rgb(0.97f, 0.97f, 0.97f)},
                             {Rgb(0.1f, 0.2f, 0.55f), Rgb(0.97f, 0.97f, 0.97f)},
                             {Rgb(0.75f, 0.08f, 0.06f), Rgb(0.97f, 0.97f, 0.97f)},
                             {Rgb(0.95f, 0.95f, 0.92f), Rgb(0.05f, 0.05f, 0.05f)}};
  const Rgb bg = schemes[seed % 4][0], fg = schemes[seed % 4][1];
  cv.Fill([&](float, float, int, int) -> Rgb { return bg; });
  const int b = n / 24;
  FillRect(cv, b, b, n - 1 - b, 2 * b, fg);
  FillRect(cv, b, n - 1 - 2 * b, n - 1 - b, n - 1 - b, fg);
  FillRect(cv, b, b, 2 * b, n - 1 - b, fg);
  FillRect(cv, n - 1 - 2 * b, b, n - 1 - b, n - 1 - b, fg);
  // Pictogram: a few blocks on the left half.
  for (int k = 0; k < 4; ++k) {
    const int x0 = rnd.Int(3 * b, n / 3), y0 = rnd.Int(3 * b, n - 6 * b);
    FillRect(cv, x0, y0, x0 + rnd.Int(b, 4 * b), y0 + rnd.Int(b, 4 * b), fg);
  }
  Glyphs(cv, n / 2, n / 3, 4, 2, std::max(1, n / 48), fg, seed * 31u + 7u);
}


// Carpet tiles: four 50 cm tiles per repeat, laid quarter-turned as offices lay them (the pile rows of
// neighbouring tiles run across each other, so the tiles look alternately lighter and darker), with dark
// seams between the tiles and sparse flecks of lighter and darker yarn (a "tweed" tile). Tiles seamlessly.
void CarpetTiles(Canvas& cv, uint32_t seed) {
  const int n = cv.size();
  const int cells = std::max(4, n / 16);  // fleck lattice: one possible fleck per cell
  cv.Fill([&](float x, float y, int px, int py) -> Rgb {
    const int tx = x < 0.5f ? 0 : 1, ty = y < 0.5f ? 0 : 1;
    const bool across = ((tx + ty) % 2) == 1;
    const float fx = x * 2 - tx, fy = y * 2 - ty;  // position in the tile, 0..1
    const float along = across ? fx : fy;
    const float rows = 0.5f + 0.5f * std::sin(along * 6.2831853f * 24.0f);  // pile rows, 24 per tile
    const float fibre = Unit(Hash(static_cast<uint32_t>(px), static_cast<uint32_t>(py), seed)) - 0.5f;
    const float mottle = Fbm(x, y, 4, 3, seed + 1) - 0.5f;
    const float tile_tone = (across ? 0.93f : 1.05f) +
                            0.04f * (Unit(Hash(static_cast<uint32_t>(tx), static_cast<uint32_t>(ty), seed + 5)) - 0.5f);
    float v = tile_tone * (0.9f + 0.12f * rows + 0.14f * fibre + 0.12f * mottle);
    Rgb c = Rgb(0.30f, 0.32f, 0.40f) * v;
    // Flecks: a short dash of other yarn, along the pile rows, in a few lattice cells.
    const int cx = std::min(cells - 1, static_cast<int>(x * cells)), cy = std::min(cells - 1, static_cast<int>(y * cells));
    const uint32_t h = Hash(static_cast<uint32_t>(cx), static_cast<uint32_t>(cy), seed + 9);
    if (Unit(h) < 0.12f) {
      const float ox = x * cells - cx - 0.5f, oy = y * cells - cy - 0.5f;
      const float a = across ? ox : oy, b = across ? oy : ox;
      if (a * a / 0.16f + b * b / 0.025f < 1.0f) {
        const float pick = Unit(Hash(h, 1u, seed));
        c = pick < 0.45f ? Rgb(0.62f, 0.63f, 0.66f) : pick < 0.85f ? Rgb(0.10f, 0.11f, 0.16f) : Rgb(0.55f, 0.22f, 0.16f);
      }
    }
    // Seams: a thin dark line where two tiles meet (at the texture's edges and its middle).
    const float edge = std::min({fx, 1 - fx, fy, 1 - fy}) * n / 2;  // in pixels
    if (edge < 0.9f) c *= 0.55f;
    return c;
  });
}

// A panel radiator seen from the front: vertical convector channels with rounded profiles, the grille of the
// top cover, a shadow line at the bottom, a thermostatic valve at one end and a small maker's label.
void Radiator(Canvas& cv, uint32_t seed) {
  Stream rnd(seed);
  const int n = cv.size();
  const int channels = 22 + static_cast<int>(seed % 6u);
  const bool valve_right = (seed % 2u) == 0;
  cv.Fill([&](float x, float y, int px, int) -> Rgb {
    const float grain = 0.02f * (Fbm(x, y, 8, 2, seed) - 0.5f);
    if (x < 0.015f || x > 0.985f) return Rgb(0.86f, 0.86f, 0.84f) * (1 + grain);  // end caps
    if (y < 0.07f) {  // top grille: slots between the cover's bars
      const bool slot = (px / std::max(2, n / 100)) % 2 == 0 && y > 0.015f && y < 0.06f;
      return slot ? Rgb(0.18f, 0.18f, 0.18f) : Rgb(0.9f, 0.9f, 0.88f);
    }
    if (y > 0.965f) return Rgb(0.55f, 0.55f, 0.53f);  // bottom edge in its own shadow
    const float f = x * channels - std::floor(x * channels);
    float v = 0.7f + 0.28f * std::sin(3.14159265f * f);
    if (f < 0.06f || f > 0.94f) v = 0.5f;  // the groove between two channels
    return Rgb(0.92f, 0.92f, 0.9f) * (v + grain);
  });
  // Thermostatic valve head (a white disc with a grey ring and a number scale) low at one end.
  const int cx = valve_right ? n - n / 18 : n / 18, cy = n * 3 / 4, r = n / 26;
  for (int yy = cy - 2 * r; yy <= cy + 2 * r; ++yy)
    for (int xx = cx - r; xx <= cx + r; ++xx) {
      if (xx < 0 || yy < 0 || xx >= n || yy >= n) continue;
      const float dx = static_cast<float>(xx - cx) / r, dy = static_cast<float>(yy - cy) / (2.0f * r);
      const float d2 = dx * dx + dy * dy;
      if (d2 <= 1.0f) cv.at(xx, yy) = d2 > 0.6f ? Rgb(0.35f, 0.35f, 0.37f) : Rgb(0.96f, 0.96f, 0.95f);
    }
  Glyphs(cv, cx - r / 2, cy - r / 2, 1, 3, std::max(1, n / 400), Rgb(0.2f, 0.2f, 0.2f), seed + 3);
  // Maker's label near the bottom, on the opposite end.
  const int lx = valve_right ? n / 12 : n - n / 12 - n / 10, ly = n * 7 / 8;
  FillRect(cv, lx, ly, lx + n / 10, ly + n / 40, Rgb(0.75f, 0.75f, 0.76f));
  Glyphs(cv, lx + 2, ly + 2, std::max(1, n / 80), 1, std::max(1, n / 512), Rgb(0.1f, 0.1f, 0.12f), Hash(seed, 7u, rnd.Int(0, 99)));
}

// A wall plate, picked by the seed: 0 a switched double socket, 1 a light switch (one or two rockers),
// 2 a data outlet (two network ports and a label), 3 a switched single socket. Off-white plastic with a
// bevelled edge and screw heads; u runs across the plate (stretched over its width).
void WallPlate(Canvas& cv, uint32_t seed) {
  const int n = cv.size();
  const int kind = static_cast<int>(seed % 4u);
  cv.Fill([&](float x, float y, int, int) -> Rgb {
    const float edge = std::min({x, 1 - x, y, 1 - y});
    const float bevel = edge < 0.06f ? 0.78f + 2.5f * edge : 0.93f;
    const float shade = edge < 0.06f && (x < 0.06f || y < 0.06f) ? 1.04f : 1.0f;  // lit from above-left
    return Rgb(0.95f, 0.94f, 0.9f) * std::min(1.0f, bevel * shade);
  });
  const Rgb hole(0.06f, 0.06f, 0.06f), rocker(0.98f, 0.98f, 0.96f), rim(0.7f, 0.7f, 0.68f);
  auto rect = [&](float x0, float y0, float x1, float y1, const Rgb& c) {
    FillRect(cv, static_cast<int>(x0 * n), static_cast<int>(y0 * n), static_cast<int>(x1 * n), static_cast<int>(y1 * n), c);
  };
  auto screw = [&](float x, float y) {
    const int cx = static_cast<int>(x * n), cy = static_cast<int>(y * n), r = std::max(1, n / 40);
    for (int yy = cy - 2 * r; yy <= cy + 2 * r; ++yy)
      for (int xx = cx - r; xx <= cx + r; ++xx) {
        const float dx = static_cast<float>(xx - cx) / r, dy = static_cast<float>(yy - cy) / (2.0f * r);
        if (xx >= 0 && yy >= 0 && xx < n && yy < n && dx * dx + dy * dy <= 1) cv.at(xx, yy) = Rgb(0.6f, 0.6f, 0.58f);
      }
    FillRect(cv, cx - r, cy, cx + r, cy, Rgb(0.3f, 0.3f, 0.3f));
  };
  auto outlet = [&](float cx, float w) {  // three-pin outlet centred at cx, w wide, with its rocker switch
    const float sx = w / 8;
    rect(cx - sx * 0.5f, 0.22f, cx + sx * 0.5f, 0.42f, hole);               // earth
    rect(cx - sx * 2.5f, 0.55f, cx - sx * 1.1f, 0.65f, hole);                // line
    rect(cx + sx * 1.1f, 0.55f, cx + sx * 2.5f, 0.65f, hole);                // neutral
    rect(cx + sx * 2.8f, 0.2f, cx + sx * 3.9f, 0.5f, rim);                   // switch surround
    rect(cx + sx * 2.9f, 0.22f, cx + sx * 3.8f, 0.36f, Rgb(0.75f, 0.1f, 0.08f));  // "on" mark
    rect(cx + sx * 2.9f, 0.36f, cx + sx * 3.8f, 0.48f, rocker);
  };
  switch (kind) {
    case 0:
      outlet(0.28f, 0.4f);
      outlet(0.68f, 0.4f);
      screw(0.48f, 0.8f);
      break;
    case 1: {
      const int rockers = 1 + static_cast<int>((seed / 4u) % 2u);
      for (int k = 0; k < rockers; ++k) {
        const float x0 = rockers == 1 ? 0.32f : 0.18f + 0.34f * k, x1 = x0 + (rockers == 1 ? 0.36f : 0.3f);
        rect(x0 - 0.02f, 0.2f, x1 + 0.02f, 0.8f, rim);
        rect(x0, 0.22f, x1, 0.5f, rocker);
        rect(x0, 0.5f, x1, 0.78f, Rgb(0.82f, 0.82f, 0.8f));  // the rocker's lower half, tilted away
      }
      screw(0.5f, 0.1f);
      screw(0.5f, 0.9f);
      break;
    }
    case 2:
      for (int k = 0; k < 2; ++k) {
        const float x0 = 0.17f + 0.4f * k;
        rect(x0, 0.25f, x0 + 0.26f, 0.62f, Rgb(0.25f, 0.26f, 0.28f));
        rect(x0 + 0.05f, 0.33f, x0 + 0.21f, 0.55f, hole);
        rect(x0 + 0.1f, 0.3f, x0 + 0.16f, 0.33f, hole);
      }
      rect(0.2f, 0.7f, 0.8f, 0.84f, Rgb(0.98f, 0.98f, 0.98f));
      Glyphs(cv, n / 4, static_cast<int>(0.72f * n), 6, 1, std::max(1, n / 80), Rgb(0.1f, 0.1f, 0.1f), seed + 11);
      break;
    default:
      outlet(0.42f, 0.6f);
      screw(0.12f, 0.5f);
      screw(0.88f, 0.5f);
      break;
  }
}

// A notice board: cork in an aluminium frame, with pinned sheets (memos, lists, a calendar, coloured flyers)
// that carry lines of text, each held by a coloured pin.
void NoticeBoard(Canvas& cv, uint32_t seed) {
  Stream rnd(seed);
  const int n = cv.size();
  cv.Fill([&](float x, float y, int px, int py) -> Rgb {
    const float grain = Unit(Hash(static_cast<uint32_t>(px), static_cast<uint32_t>(py), seed)) - 0.5f;
    const float blotch = Fbm(x, y, 16, 3, seed + 1) - 0.5f;
    return Rgb(0.6f, 0.43f, 0.26f) * (0.95f + 0.35f * grain + 0.3f * blotch);
  });
  const Rgb papers[6] = {Rgb(0.96f, 0.96f, 0.94f), Rgb(0.97f, 0.93f, 0.55f), Rgb(0.7f, 0.85f, 0.95f),
                         Rgb(0.96f, 0.75f, 0.8f), Rgb(0.75f, 0.92f, 0.7f), Rgb(0.96f, 0.96f, 0.94f)};
  const int sheets = rnd.Int(9, 14);
  for (int s = 0; s < sheets; ++s) {
    const int w = rnd.Int(n / 9, n / 4), h = static_cast<int>(w * rnd.Uniform(0.7f, 1.45f));
    const int x0 = rnd.Int(n / 30, n - n / 30 - w), y0 = rnd.Int(n / 30, std::max(n / 30, n - n / 30 - h));
    const Rgb paper = papers[rnd.Int(0, 5)];
    FillRect(cv, x0 + 2, y0 + 2, x0 + w + 2, y0 + h + 2, Rgb(0.3f, 0.22f, 0.13f));  // shadow on the cork
    FillRect(cv, x0, y0, x0 + w, y0 + h, paper);
    const int style = rnd.Int(0, 3);
    const int cell = std::max(1, n / 300);
    if (style == 0) {  // a calendar: a title and a grid of days
      FillRect(cv, x0 + w / 10, y0 + h / 12, x0 + w - w / 10, y0 + h / 5, HsvColor(rnd.Uniform(), 0.7f, 0.7f));
      for (int k = 0; k <= 7; ++k) FillRect(cv, x0 + w / 10 + k * (w * 8 / 10) / 7, y0 + h / 4, x0 + w / 10 + k * (w * 8 / 10) / 7, y0 + h - h / 10, Rgb(0.3f, 0.3f, 0.3f));
      for (int k = 0; k <= 5; ++k) FillRect(cv, x0 + w / 10, y0 + h / 4 + k * (h * 13 / 20) / 5, x0 + w - w / 10, y0 + h / 4 + k * (h * 13 / 20) / 5, Rgb(0.3f, 0.3f, 0.3f));
    } else if (style == 1) {  // a flyer: a coloured picture block and a headline
      FillRect(cv, x0 + w / 8, y0 + h / 8, x0 + w - w / 8, y0 + h / 2, HsvColor(rnd.Uniform(), 0.8f, 0.6f));
      Glyphs(cv, x0 + w / 8, y0 + h * 6 / 10, std::max(1, (w * 3 / 4) / (12 * cell)), 2, 2 * cell, Rgb(0.1f, 0.1f, 0.1f), Hash(seed, static_cast<uint32_t>(s), 3u));
    } else {  // a memo or list: lines of text
      Glyphs(cv, x0 + w / 10, y0 + h / 10, std::max(1, (w * 8 / 10) / (6 * cell)), std::max(1, (h * 8 / 10) / (9 * cell) / 2), cell,
             Rgb(0.08f, 0.08f, 0.15f), Hash(seed, static_cast<uint32_t>(s), 4u));
    }
    // The pin.
    const int pcx = x0 + w / 2, pcy = y0 + h / 20 + 2, r = std::max(2, n / 120);
    const Rgb pin = HsvColor(rnd.Uniform(), 0.9f, 0.85f);
    for (int yy = pcy - r; yy <= pcy + r; ++yy)
      for (int xx = pcx - r; xx <= pcx + r; ++xx)
        if (xx >= 0 && yy >= 0 && xx < n && yy < n && (xx - pcx) * (xx - pcx) + (yy - pcy) * (yy - pcy) <= r * r) cv.at(xx, yy) = pin;
  }
  const int frame = std::max(2, n / 50);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      if (x < frame || y < frame || x >= n - frame || y >= n - frame) cv.at(x, y) = Rgb(0.72f, 0.73f, 0.75f) * (x < frame || y < frame ? 1.1f : 0.85f);
}

}  // namespace

TextureImage GenerateTexture(TextureKind kind, uint32_t seed, int size_px) {
  if (size_px < 8 || size_px > 4096) throw std::invalid_argument("texture size must be 8..4096 pixels");
  Canvas cv(size_px);
  switch (kind) {
    case TextureKind::kBrick: Brick(cv, seed); break;
    case TextureKind::kConcrete: Concrete(cv, seed); break;
    case TextureKind::kBark: Bark(cv, seed); break;
    case TextureKind::kFoliage: Foliage(cv, seed); break;
    case TextureKind::kGrass: Grass(cv, seed); break;
    case TextureKind::kAsphalt: Asphalt(cv, seed); break;
    case TextureKind::kWood: Wood(cv, seed); break;
    case TextureKind::kCarpet: Carpet(cv, seed); break;
    case TextureKind::kPaintedWall: PaintedWall(cv, seed); break;
    case TextureKind::kMetal: Metal(cv, seed); break;
    case TextureKind::kTile: Tile(cv, seed); break;
    case TextureKind::kPoster: Poster(cv, seed); break;
    case TextureKind::kBooks: Spines(cv, seed, false); break;
    case TextureKind::kBinders: Spines(cv, seed, true); break;
    case TextureKind::kWhiteboard: Whiteboard(cv, seed); break;
    case TextureKind::kScreen: Screen(cv, seed); break;
    case TextureKind::kKeyboard: Keyboard(cv, seed); break;
    case TextureKind::kWindowView: WindowView(cv, seed); break;
    case TextureKind::kSign: Sign(cv, seed); break;
    case TextureKind::kCarpetTiles: CarpetTiles(cv, seed); break;
    case TextureKind::kRadiator: Radiator(cv, seed); break;
    case TextureKind::kWallPlate: WallPlate(cv, seed); break;
    case TextureKind::kNoticeBoard: NoticeBoard(cv, seed); break;
  }
  return cv.ToImage();
}

Eigen::Vector3f MeanLinearColor(const TextureImage& texture) {
  std::array<float, 256> decode;
  for (int i = 0; i < 256; ++i) {
    const float c = i / 255.0f;
    decode[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const std::size_t pixels = texture.rgb.size() / 3;
  for (std::size_t i = 0; i < pixels; ++i) {
    for (int c = 0; c < 3; ++c) sum[c] += decode[texture.rgb[i * 3 + c]];
  }
  if (pixels == 0) return Eigen::Vector3f::Zero();
  return (sum / static_cast<double>(pixels)).cast<float>();
}

}  // namespace simloc::render
