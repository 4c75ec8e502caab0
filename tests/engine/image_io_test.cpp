// Images round-trip through EXR, PNG gets written, and writes are atomic.
#include "engine/image_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/scratch_folder.hpp"

namespace gspm {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  return test::freshFolder("gspm-test-" + name);
}

Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y) = Color(x * 0.1f, y * 0.2f, 3.5f);
  return img;
}

size_t filesIn(const fs::path& d) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}

TEST(ImageIo, ExrRoundTripsLinearValuesAndPngIsWritten) {
  const fs::path d = freshDir("roundtrip");
  const Image img = gradient(7, 5);
  const auto [exr, png] = writeExrAndPng((d / "a.exr").string(), img, {{"spp", "4"}});
  const Image back = readImage(exr);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  for (size_t i = 0; i < img.pixels.size(); ++i) EXPECT_EQ(back.pixels[i], img.pixels[i]);
  const Image pngBack = readImage(png);
  EXPECT_EQ(pngBack.width, 7);
  EXPECT_NEAR(pngBack.at(0, 0).b, 1.0f, 1e-6f);  // 3.5 clamps to white
  EXPECT_EQ(filesIn(d), 2u) << "no temporary files are left behind";
}

// writePng stores sRGB; reading it back (as a --reference, say) gives the
// linear values again, to 8-bit quantisation, not the encoded ones.
TEST(ImageIo, EightBitPngReadsBackLinear) {
  const fs::path d = freshDir("srgb");
  Image img(3, 1);
  img.at(0, 0) = Color(0.0f);
  img.at(1, 0) = Color(0.214f);  // sRGB 0.5
  img.at(2, 0) = Color(0.75f);
  writePng((d / "a.png").string(), img);
  const Image back = readImage((d / "a.png").string());
  EXPECT_NEAR(back.at(0, 0).g, 0.0f, 1e-6f);
  // One step of 8-bit sRGB near 0.5 is about 0.4% of the value.
  EXPECT_NEAR(back.at(1, 0).g, 0.214f, 0.003f);
  EXPECT_NEAR(back.at(2, 0).g, 0.75f, 0.004f);
}

TEST(ImageIo, FailedWriteLeavesNoFileAndOldFileSurvives) {
  const fs::path d = freshDir("atomic");
  const std::string path = (d / "keep.txt").string();
  writeTextAtomically(path, "old");
  EXPECT_THROW(writeAtomically(path,
                               [](const std::string& tmp) {
                                 std::ofstream(tmp) << "half-written";
                                 throw std::runtime_error("disk full");
                               }),
               std::runtime_error);
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
  EXPECT_EQ(filesIn(d), 1u) << "the temporary file is removed";
}

// A batch replaces all of its files or none: here the second cannot be
// written, so the first keeps its old content and no temporary is left.
TEST(ImageIo, BatchThatFailsReplacesNone) {
  const fs::path d = freshDir("batch");
  const std::string first = (d / "a.txt").string();
  writeTextAtomically(first, "old");
  try {
    writeFilesAtomically({{first, "new"}, {(d / "no" / "b.txt").string(), "new"}});
    ADD_FAILURE() << "the batch wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("b.txt: cannot write: No such file or directory"),
              std::string::npos)
        << e.what();
  }
  std::ifstream in(first);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
  EXPECT_EQ(filesIn(d), 1u);
  EXPECT_EQ(whyNotWritable(first), "");
  EXPECT_EQ(whyNotWritable(d.string()), "is a directory");
  EXPECT_EQ(whyNotWritable("/dev/null"),
            "is not a regular file (gspm replaces the file it writes)");
  EXPECT_EQ(filesIn(d), 1u) << "the trial files are removed";
}

TEST(ImageIo, WriteIntoMissingDirectoryThrows) {
  const fs::path d = freshDir("missing");
  EXPECT_THROW(writeExr((d / "no" / "such" / "x.exr").string(), gradient(2, 2), {}),
               std::runtime_error);
  EXPECT_EQ(filesIn(d), 0u);
}

}  // namespace
}  // namespace gspm
