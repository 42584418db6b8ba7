// The shipped seed dataset (tests/data/datasets/tiny, the libFuzzer dataset target's seed) loads with its images,
// and every folder of the bad-dataset corpus (tests/data/bad_datasets/: one per class, and the reproducers of fuzz
// findings) is refused with an InputError naming a file of that folder, never a crash or another exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "localizer/common/input_error.h"
#include "sim/recording/dataset_loader.h"

namespace simloc::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(SIMLOC_DATA_DIR) / "tests" / "data";

TEST(DatasetLoaderTest, ShippedSeedDatasetLoadsWithItsImages) {
  const Dataset ds = LoadDataset(kData / "datasets" / "tiny");
  ASSERT_EQ(ds.frames.size(), 3u);
  EXPECT_EQ(ds.intrinsics.width_px, 8);
  EXPECT_EQ(ds.intrinsics.height_px, 6);
  for (std::size_t i = 0; i < ds.frames.size(); ++i) {
    const Image image = LoadDatasetImage(ds, i);
    EXPECT_EQ(image.rgb.size(), 8u * 6u * 3u);
    EXPECT_EQ(image.depth_m.size(), 8u * 6u);
  }
}

TEST(DatasetLoaderTest, BadDatasetCorpusIsRefusedWithInputError) {
  const fs::path dir = kData / "bad_datasets";
  int cases = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (!entry.is_directory()) continue;
    ++cases;
    const std::string name = entry.path().filename().string();
    try {
      const Dataset ds = LoadDataset(entry.path());
      for (std::size_t i = 0; i < ds.frames.size(); ++i) LoadDatasetImage(ds, i);
      ADD_FAILURE() << name << " loaded";
    } catch (const InputError& e) {
      EXPECT_NE(e.file().find(name), std::string::npos) << name << ": " << e.what();
    }
  }
  EXPECT_GT(cases, 0);
}

}  // namespace
}  // namespace simloc::sim
