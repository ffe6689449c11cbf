#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_output.hpp>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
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

/// Every sample as the file stores it (alpha not multiplied in), as 16-bit
/// values (8-bit files scaled by 257).
std::vector<uint16_t> read_stored(const fs::path& path, int& channels) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  channels = spec.nchannels;
  std::vector<uint16_t> px(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT16, px.data()));
  in->close();
  return px;
}

/// A film of varied colours and coverage, to compare writers on.
Film varied_film() {
  Film film(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      film.add_sample(x, y, Rgb{x / 6.0, y / 4.0, 0.013 * (x + 7 * y)}, (x + y) % 3 == 0 ? 1.0 : 0.0);
      film.add_sample(x, y, Rgb{0.5, 0.001 * x, 1.2}, 1.0);
    }
  return film;
}

/// The bodies of a PNG file's chunks of one type, in file order.
std::vector<std::string> png_chunks(const fs::path& path, const std::string& type) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> out;
  for (size_t at = 8; at + 12 <= bytes.size();) {
    const auto byte = [&](size_t i) { return static_cast<uint32_t>(static_cast<unsigned char>(bytes[i])); };
    const uint32_t length = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
    if (bytes.compare(at + 4, 4, type) == 0) out.push_back(bytes.substr(at + 8, length));
    at += 12 + length;
  }
  return out;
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

// PNG goes through libpng, other formats through OpenImageIO. The PNG must
// hold what OpenImageIO's own PNG writer makes of the same samples (taken
// from a TIFF, which stores them as given): 8 and 16 bits, with alpha.
TEST(WriteImage, PngHoldsWhatOpenImageIoWroteForTheSameSamples) {
  const Film film = varied_film();
  for (const int bits : {8, 16}) {
    OutputOptions o;
    o.alpha = true;
    o.bits_per_channel = bits;
    const std::string tag = std::to_string(bits);
    const fs::path png = scratch("ours-" + tag + ".png"), tif = scratch("samples-" + tag + ".tif"),
                   theirs = scratch("theirs-" + tag + ".png");
    write_image(film, png, o);
    write_image(film, tif, o);
    const OIIO::TypeDesc type = bits == 8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16;
    {
      OIIO::ImageSpec config;  // the samples as stored, not premultiplied on reading
      config.attribute("oiio:UnassociatedAlpha", 1);
      auto in = OIIO::ImageInput::open(tif.string(), &config);
      ASSERT_TRUE(in);
      OIIO::ImageSpec spec = in->spec();
      std::vector<unsigned char> samples(spec.image_bytes());
      ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, type, samples.data()));
      spec.set_format(type);
      spec.attribute("oiio:ColorSpace", "sRGB");
      spec.attribute("oiio:UnassociatedAlpha", 1);
      auto out = OIIO::ImageOutput::create(theirs.string());
      ASSERT_TRUE(out && out->open(theirs.string(), spec) && out->write_image(type, samples.data()) && out->close());
    }
    int ours_channels = 0, theirs_channels = 0;
    const std::vector<uint16_t> a = read_stored(png, ours_channels);
    const std::vector<uint16_t> b = read_stored(theirs, theirs_channels);
    EXPECT_EQ(ours_channels, 4);
    EXPECT_EQ(theirs_channels, 4);
    EXPECT_EQ(a, b) << bits << " bits";
    // Not all alike: the film's gradients reached the file.
    ASSERT_FALSE(a.empty());
    EXPECT_GT(*std::max_element(a.begin(), a.end()), *std::min_element(a.begin(), a.end()));
  }
}

// Under +UA the film's colour is premultiplied by coverage; an integer file
// stores it divided by alpha in linear light and then encoded (POV-Ray 3.7's
// rule), a floating-point one keeps it premultiplied.
TEST(WriteImage, AlphaFilesStoreColourApartFromAlphaDividedInLinearLight) {
  Film film(2, 1);
  film.add_sample(0, 0, Rgb{0.25, 0.125, 0.0625}, 0.5);  // (0.5, 0.25, 0.125) at half coverage
  film.add_sample(1, 0, Rgb{0.0}, 0.0);                   // nothing: black, transparent
  OutputOptions o;
  o.alpha = true;
  for (const char* name : {"alpha-linear.png", "alpha-linear.tif"}) {
    const fs::path path = scratch(name);
    write_image(film, path, o);
    int channels = 0;
    const std::vector<uint16_t> px = read_stored(path, channels);
    ASSERT_EQ(channels, 4) << name;
    EXPECT_EQ(px[0], 257 * encode_channel(0.5, o)) << name;
    EXPECT_EQ(px[1], 257 * encode_channel(0.25, o)) << name;
    EXPECT_EQ(px[2], 257 * encode_channel(0.125, o)) << name;
    EXPECT_EQ(px[3], 257 * 128) << name;
    EXPECT_EQ(px[4] + px[5] + px[6] + px[7], 0) << name;
  }
  const fs::path exr = scratch("alpha-linear.exr");
  write_image(film, exr, o);
  auto in = OIIO::ImageInput::open(exr.string());
  ASSERT_TRUE(in);
  std::vector<float> f(8);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, f.data()));
  EXPECT_FLOAT_EQ(f[0], 0.25f);
  EXPECT_FLOAT_EQ(f[3], 0.5f);
}

// The file says how its values are encoded: sRGB by default (PNG's sRGB
// chunk with its gAMA 1/2.2 and cHRM fallbacks), a power law as a gAMA of
// 1 / File_Gamma (POV-Ray 3.7 writes the same), and nothing when gamma
// correction is off.
TEST(WriteImage, PngStatesItsTransferCurve) {
  const Film film = varied_film();
  const fs::path srgb = scratch("srgb.png"), power = scratch("power.png"), plain = scratch("plain.png");
  write_image(film, srgb, OutputOptions{});
  OutputOptions gamma;
  gamma.file_gamma = 2.5;
  write_image(film, power, gamma);
  OutputOptions off;
  off.gamma_correction = false;
  write_image(film, plain, off);

  EXPECT_EQ(png_chunks(srgb, "sRGB").size(), 1u);
  EXPECT_EQ(png_chunks(srgb, "cHRM").size(), 1u);
  ASSERT_EQ(png_chunks(srgb, "gAMA").size(), 1u);
  EXPECT_EQ(png_chunks(srgb, "gAMA")[0], std::string("\x00\x00\xb1\x8f", 4));  // 45455: 1/2.2
  EXPECT_TRUE(png_chunks(power, "sRGB").empty());
  ASSERT_EQ(png_chunks(power, "gAMA").size(), 1u);
  EXPECT_EQ(png_chunks(power, "gAMA")[0], std::string("\x00\x00\x9c\x40", 4));  // 40000: 1/2.5
  EXPECT_TRUE(png_chunks(plain, "sRGB").empty());
  EXPECT_TRUE(png_chunks(plain, "gAMA").empty());
  // OpenImageIO reads the first as sRGB, as it did when it wrote them.
  auto in = OIIO::ImageInput::open(srgb.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_string_attribute("oiio:ColorSpace"), "sRGB");
}

}  // namespace
}  // namespace vermeer
