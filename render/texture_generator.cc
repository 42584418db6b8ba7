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
