#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_output.hpp>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <vector>

namespace vermeer {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("vermeer-image-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::vector<unsigned char> read_rgb8(const fs::path& path, int& w, int& h, int& channels) {
  auto in = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  w = spec.width;
  h = spec.height;
  channels = spec.nchannels;
  std::vector<unsigned char> px(static_cast<size_t>(w * h * channels));
  EXPECT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, px.data()));
  in->close();
  return px;
}

TEST(EncodeChannel, SrgbOfLinearValues) {
  OutputOptions o;  // assumed_gamma 1, sRGB file
  EXPECT_EQ(encode_channel(0.0, o), 0);
  EXPECT_EQ(encode_channel(1.0, o), 255);
  EXPECT_EQ(encode_channel(2.0, o), 255);   // clipped
  EXPECT_EQ(encode_channel(-1.0, o), 0);    // clipped
  // sRGB(0.5) = 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 -> 187.52 -> 188
  EXPECT_EQ(encode_channel(0.5, o), 188);
  // linear segment: 0.002 * 12.92 * 255 = 6.59 -> 7
  EXPECT_EQ(encode_channel(0.002, o), 7);
}

TEST(EncodeChannel, AssumedGammaDecodesFirst) {
  OutputOptions o;
  o.assumed_gamma = 2.2;
  o.file_gamma = 2.2;  // same gamma both ways: the value passes unchanged
  EXPECT_EQ(encode_channel(0.5, o), 128);  // 127.5 rounds up
  o.file_gamma = 1.0;                      // linear file: 0.5^2.2 * 255 = 55.5
  EXPECT_EQ(encode_channel(0.5, o), 55);
}

TEST(EncodeChannel, GammaCorrectionOffWritesValuesAsGiven) {
  OutputOptions o;  // sRGB file, but a pre-3.7 scene turned correction off
  o.gamma_correction = false;
  EXPECT_EQ(encode_channel(0.5, o), 128);
  EXPECT_EQ(encode_channel(0.2, o), 51);
  EXPECT_EQ(encode_channel(1.5, o), 255);  // still clipped
}

TEST(WriteImage, RoundTripThroughOpenImageIO) {
  Film film(3, 2);
  film.add_sample(0, 0, Rgb{1, 0, 0});
  film.add_sample(1, 0, Rgb{0, 1, 0});
  film.add_sample(2, 0, Rgb{0, 0, 1});
  film.add_sample(0, 1, Rgb{0.5, 0.5, 0.5});
  film.add_sample(1, 1, Rgb{0.002, 0.2, 0.8});
  film.add_sample(2, 1, Rgb{0, 0, 0});
  const fs::path path = scratch("roundtrip.png");
  OutputOptions o;
  write_image(film, path, o);
  int w = 0, h = 0, c = 0;
  const auto px = read_rgb8(path, w, h, c);
  ASSERT_EQ(w, 3);
  ASSERT_EQ(h, 2);
  ASSERT_EQ(c, 3);
  auto at = [&](int x, int y, int k) { return static_cast<int>(px[static_cast<size_t>((y * w + x) * c + k)]); };
  EXPECT_EQ(at(0, 0, 0), 255);
  EXPECT_EQ(at(0, 0, 1), 0);
  EXPECT_EQ(at(1, 0, 1), 255);
  EXPECT_EQ(at(2, 0, 2), 255);
  EXPECT_EQ(at(0, 1, 0), 188);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(at(1, 1, k), static_cast<int>(encode_channel(film.mean(1, 1)[k], o)));
  // No temporary file is left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(path.parent_path())) files += e.path().filename().string().find(".tmp") != std::string::npos;
  EXPECT_EQ(files, 0);
}

TEST(WriteImage, AlphaChannelIsWrittenWhenAsked) {
  Film film(1, 1);
  film.add_sample(0, 0, Rgb{1, 1, 1}, 0.0);
  film.add_sample(0, 0, Rgb{1, 1, 1}, 1.0);
  const fs::path path = scratch("alpha.png");
  OutputOptions o;
  o.alpha = true;
  write_image(film, path, o);
  int w = 0, h = 0, c = 0;
  const auto px = read_rgb8(path, w, h, c);
  ASSERT_EQ(c, 4);
  EXPECT_EQ(static_cast<int>(px[3]), 128);
}

TEST(WriteImage, FailureLeavesExistingFileUntouched) {
  const fs::path path = scratch("existing.png");
  {
    std::ofstream out(path);
    out << "precious";
  }
  Film film(2, 2);
  OutputOptions o;
  o.bits_per_channel = 12;  // refused
  EXPECT_THROW(write_image(film, path, o), KernelError);
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "precious");
}

TEST(WriteImage, UnwritableFolderThrowsAndLeavesNothing) {
  Film film(2, 2);
  const fs::path path = scratch("missing-folder") / "sub" / "out.png";
  EXPECT_THROW(write_image(film, path, OutputOptions{}), KernelError);
  EXPECT_FALSE(fs::exists(path));
}

TEST(WriteImage, ReplacesAnExistingImage) {
  const fs::path path = scratch("replace.png");
  Film a(2, 2), b(4, 4);
  write_image(a, path, OutputOptions{});
  write_image(b, path, OutputOptions{});
  int w = 0, h = 0, c = 0;
  read_rgb8(path, w, h, c);
  EXPECT_EQ(w, 4);
}

}  // namespace
}  // namespace vermeer
