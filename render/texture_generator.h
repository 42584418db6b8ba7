// Procedural textures: deterministic RGB8 images from (kind, seed, size) for the surfaces of simulated worlds.
// Everything comes from an integer hash of (x, y, seed), never from std:: distributions, so the same inputs
// give the same bytes on every platform. Surface textures tile seamlessly (the noise lattices are periodic);
// posters are one-off pictures with many corners, blobs and glyph-like marks, so feature detectors
// (SIFT, ORB) find plenty of distinctive keypoints, and different seeds give different pictures.
#pragma once

#include <cstdint>

#include "render/renderer.h"

namespace simloc::render {

// kPoster and the kinds after it up to kSign are pictures, stretched once over a face: a row of book spines, of
// binders, a written-on whiteboard, a computer screen, a keyboard seen from above, the view out of a window, a
// sign; then kRadiator (a panel radiator's front), kWallPlate (a socket, switch or data-outlet plate) and
// kNoticeBoard (a cork board with pinned papers) are pictures too. kCarpetTiles is a surface: four 50 cm carpet
// tiles per repeat, laid quarter-turned, with seams and yarn flecks.
enum class TextureKind { kBrick, kConcrete, kBark, kFoliage, kGrass, kAsphalt, kWood, kCarpet, kPaintedWall,
                         kMetal, kTile, kPoster, kBooks, kBinders, kWhiteboard, kScreen, kKeyboard, kWindowView,
                         kSign, kCarpetTiles, kRadiator, kWallPlate, kNoticeBoard };

// Colours are sRGB display values in their natural hue (red brick, green grass); callers tint by multiplying.
// size_px: edge length, 8..4096. Throws std::invalid_argument outside that range.
TextureImage GenerateTexture(TextureKind kind, uint32_t seed, int size_px);

// Mean colour of a texture in linear light (sRGB decoded), e.g. to tint it to a wanted mean.
Eigen::Vector3f MeanLinearColor(const TextureImage& texture);

}  // namespace simloc::render
