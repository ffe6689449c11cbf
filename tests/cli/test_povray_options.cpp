// POV-Ray's switches and INI settings mean what they mean to POV-Ray
// ("Command-line and INI-File Options", POV-Ray 3.7 documentation).

#include "animation.hpp"
#include "povray_options.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace vermeer::cli;

namespace {

RenderRequest parse(const std::vector<std::string>& args) {
  RenderRequest r;
  apply_povray_arguments(args, r);
  return r;
}

}  // namespace

TEST(PovrayOptions, SizeInputOutput) {
  const auto r = parse({"+W640", "+H480", "+Iscene.pov", "+Oout.png"});
  EXPECT_EQ(r.width, 640);
  EXPECT_EQ(r.height, 480);
  EXPECT_EQ(r.input, "scene.pov");
  EXPECT_EQ(output_path(r), "out.png");
  EXPECT_TRUE(r.warnings.empty());
}

TEST(PovrayOptions, AntialiasingMethodOneOrTwo) {
  EXPECT_EQ(parse({"+A0.1", "+AM2", "s.pov"}).antialias_method, 2);
  EXPECT_EQ(parse({"+A0.1", "+AM1", "s.pov"}).antialias_method, 1);
  EXPECT_EQ(parse({"Sampling_Method=2", "s.pov"}).antialias_method, 2);
  EXPECT_TRUE(parse({"+AM2", "s.pov"}).warnings.empty());
  const auto r = parse({"+AM3", "s.pov"});
  EXPECT_EQ(r.antialias_method, 1);
  EXPECT_FALSE(r.warnings.empty()) << "an unknown method is warned about";
}

TEST(PovrayOptions, SwitchesAreCaseInsensitiveAndMinusSetsNumbersToo) {
  const auto r = parse({"-w100", "+h50", "scene.pov"});
  EXPECT_EQ(r.width, 100);
  EXPECT_EQ(r.height, 50);
}

TEST(PovrayOptions, BareSceneFileAndDerivedOutputName) {
  const auto r = parse({"dir/scene.pov"});
  EXPECT_EQ(r.input, "dir/scene.pov");
  EXPECT_EQ(output_path(r), "dir/scene.png");
}

TEST(PovrayOptions, OutputTypeAddsExtensionWhenOutputHasNone) {
  auto r = parse({"+FE", "+Orender", "s.pov"});
  EXPECT_EQ(output_path(r), "render.exr");
  r = parse({"+FN16", "s.pov"});
  EXPECT_EQ(r.output_type, "png");
  EXPECT_EQ(r.bits_per_channel, 16);
  r = parse({"+FJ", "+Oa.b/shot", "s.pov"});
  EXPECT_EQ(output_path(r), "a.b/shot.jpg");
}

TEST(PovrayOptions, MinusFMeansNoOutputFile) {
  EXPECT_FALSE(parse({"-F", "s.pov"}).write_output);
  EXPECT_TRUE(parse({"+FN", "s.pov"}).write_output);
}

TEST(PovrayOptions, AntialiasWithAndWithoutThreshold) {
  auto r = parse({"+A", "s.pov"});
  EXPECT_TRUE(r.antialias);
  EXPECT_DOUBLE_EQ(r.antialias_threshold, 0.3);
  r = parse({"+A0.1", "+R4", "s.pov"});
  EXPECT_TRUE(r.antialias);
  EXPECT_DOUBLE_EQ(r.antialias_threshold, 0.1);
  EXPECT_EQ(r.antialias_depth, 4);
  r = parse({"+A0.1", "-A", "s.pov"});
  EXPECT_FALSE(r.antialias);
}

TEST(PovrayOptions, JitterIsOnByDefaultAsInPovray) {
  EXPECT_DOUBLE_EQ(parse({"s.pov"}).antialias_jitter, 1.0);
  EXPECT_DOUBLE_EQ(parse({"-J", "s.pov"}).antialias_jitter, 0.0);
  EXPECT_DOUBLE_EQ(parse({"+J0.5", "s.pov"}).antialias_jitter, 0.5);
  EXPECT_DOUBLE_EQ(parse({"Jitter=off", "s.pov"}).antialias_jitter, 0.0);
  EXPECT_THROW(parse({"+J2", "s.pov"}), OptionError);
}

TEST(PovrayOptions, WorkThreadsIsNotWidth) {
  const auto r = parse({"+WT3", "+W200", "s.pov"});
  EXPECT_EQ(r.threads, 3);
  EXPECT_EQ(r.width, 200);
}

TEST(PovrayOptions, LibraryPathsAccumulateInOrder) {
  const auto r = parse({"+L/a", "Library_Path=/b", "+L/c", "s.pov"});
  ASSERT_EQ(r.library_paths.size(), 3u);
  EXPECT_EQ(r.library_paths[0], "/a");
  EXPECT_EQ(r.library_paths[1], "/b");
  EXPECT_EQ(r.library_paths[2], "/c");
}

TEST(PovrayOptions, DisplaySwitchesAreAcceptedSilently) {
  const auto r = parse({"-D", "+D", "+V", "-P", "s.pov"});
  EXPECT_TRUE(r.warnings.empty());
}

TEST(PovrayOptions, UnsupportedSwitchIsAWarningNotSilence) {
  const auto r = parse({"+HTx", "+SP8", "+Q9", "s.pov"});
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_NE(r.warnings[0].find("+HTx"), std::string::npos);
  EXPECT_NE(r.warnings[1].find("+SP8"), std::string::npos);
  EXPECT_NE(r.warnings[2].find("+Q9"), std::string::npos);
}

TEST(PovrayOptions, PartialRenderRowsAndColumns) {
  // "Partial Output Options": below 1 a fraction, else a 1-based number;
  // the end row and column are included.
  auto r = parse({"+W160", "+H120", "+SR0.25", "+ER90", "+SC20", "+EC0.5", "s.pov"});
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(render_region(r), (vermeer::PixelRect{19, 30, 80, 90}));
  r = parse({"+W160", "+H120", "Start_Row=1", "End_Row=1.0", "s.pov"});  // End_Row 1.0 is the whole height
  EXPECT_EQ(render_region(r), (vermeer::PixelRect{0, 0, 160, 120}));
  r = parse({"+W160", "+H120", "+EC400", "s.pov"});  // clipped to the image
  EXPECT_EQ(render_region(r), (vermeer::PixelRect{0, 0, 160, 120}));
  EXPECT_FALSE(render_region(parse({"+W16", "s.pov"})).has_value());
  EXPECT_THROW(render_region(parse({"+W160", "+H120", "+SC100", "+EC50", "s.pov"})), OptionError);
}

TEST(PovrayOptions, AnimationFramesAndClock) {
  // "Animation Options": clock = initial + (frame - initial frame) * delta.
  auto a = animation_of(parse({"+KFI1", "+KFF5", "+KI2", "+KF4", "s.pov"}));
  ASSERT_TRUE(a.on);
  ASSERT_EQ(a.frames.size(), 5u);
  EXPECT_EQ(a.frames[0].number, 1);
  EXPECT_DOUBLE_EQ(a.frames[0].clock, 2.0);
  EXPECT_DOUBLE_EQ(a.frames[2].clock, 3.0);
  EXPECT_DOUBLE_EQ(a.frames[4].clock, 4.0);
  EXPECT_EQ(a.digits, 1);
  // Cyclic: one frame more in the count, so the last frame stops short.
  a = animation_of(parse({"Initial_Frame=1", "Final_Frame=4", "Cyclic_Animation=on", "s.pov"}));
  ASSERT_EQ(a.frames.size(), 4u);
  EXPECT_DOUBLE_EQ(a.frames[3].clock, 0.75);
  EXPECT_EQ(a.final_frame, 5);
  // Subsets: frame numbers, or fractions of the frames below 1.
  a = animation_of(parse({"+KFF100", "+SF0.5", "+EF60", "s.pov"}));
  ASSERT_EQ(a.frames.size(), 11u);
  EXPECT_EQ(a.frames.front().number, 50);
  EXPECT_EQ(a.frames.back().number, 60);
  EXPECT_EQ(a.digits, 3);
  a = animation_of(parse({"+KFF10", "Frame_Step=3", "s.pov"}));
  ASSERT_EQ(a.frames.size(), 4u);
  EXPECT_EQ(a.frames[3].number, 10);
  // No Final_Frame: one image at +K's clock, not numbered.
  a = animation_of(parse({"+K0.4", "s.pov"}));
  EXPECT_FALSE(a.on);
  ASSERT_EQ(a.frames.size(), 1u);
  EXPECT_DOUBLE_EQ(a.frames[0].clock, 0.4);
  EXPECT_EQ(frame_path("out/scene.png", 7, 3), std::filesystem::path("out/scene007.png"));
  EXPECT_EQ(frame_path("scene.png", 1234, 3), std::filesystem::path("scene1234.png"));
}

TEST(PovrayOptions, ContinueTrace) {
  EXPECT_TRUE(parse({"+C", "s.pov"}).resume);
  EXPECT_FALSE(parse({"+C", "-C", "s.pov"}).resume);
  EXPECT_TRUE(parse({"Continue_Trace=on", "s.pov"}).resume);
  EXPECT_TRUE(parse({"+C", "s.pov"}).warnings.empty());
}

TEST(PovrayOptions, DeclareSettings) {
  const auto r = parse({"Declare=Size=2.5", "declare=N=3", "s.pov"});
  ASSERT_EQ(r.declares.size(), 2u);
  EXPECT_EQ(r.declares[0].first, "Size");
  EXPECT_DOUBLE_EQ(r.declares[0].second, 2.5);
  EXPECT_EQ(r.declares[1].first, "N");
  EXPECT_THROW(parse({"Declare=Size", "s.pov"}), OptionError);
  EXPECT_THROW(parse({"Declare=Size=big", "s.pov"}), OptionError);
}

TEST(PovrayOptions, BadNumbersAreUsageErrors) {
  EXPECT_THROW(parse({"+Wabc", "s.pov"}), OptionError);
  EXPECT_THROW(parse({"+W0", "s.pov"}), OptionError);
  EXPECT_THROW(parse({"+W-5", "s.pov"}), OptionError);
  EXPECT_THROW(parse({"Width=1.5", "s.pov"}), OptionError);
  EXPECT_THROW(parse({"+A-1", "s.pov"}), OptionError);
}

TEST(PovrayOptions, TwoSceneFilesIsAnError) {
  EXPECT_THROW(parse({"a.pov", "b.pov"}), OptionError);
}

TEST(PovrayOptions, IniFile) {
  const auto path = std::filesystem::temp_directory_path() / "vermeer-test-options.ini";
  {
    std::ofstream ini(path);
    ini << "; a comment\n"
           "[Low]\n"
           "Width = 64 ; trailing comment\n"
           "Height=48\n"
           "Antialias=on\n"
           "Antialias_Threshold=0.2\n"
           "Input_File_Name=\"my scene.pov\"\n"
           "Output_File_Type=E\n"
           "Declare=Q=7\n"
           "+WT2\n";
  }
  RenderRequest r;
  read_ini_file(path, r);
  EXPECT_EQ(r.width, 64);
  EXPECT_EQ(r.height, 48);
  EXPECT_TRUE(r.antialias);
  EXPECT_DOUBLE_EQ(r.antialias_threshold, 0.2);
  EXPECT_EQ(r.input, "my scene.pov");
  EXPECT_EQ(r.output_type, "exr");
  EXPECT_EQ(r.threads, 2);
  ASSERT_EQ(r.declares.size(), 1u);
  EXPECT_DOUBLE_EQ(r.declares[0].second, 7.0);
  std::filesystem::remove(path);
}

TEST(PovrayOptions, IniFileErrorsNameTheLine) {
  const auto path = std::filesystem::temp_directory_path() / "vermeer-test-bad.ini";
  {
    std::ofstream ini(path);
    ini << "Width=64\nnonsense line\n";
  }
  RenderRequest r;
  try {
    read_ini_file(path, r);
    FAIL() << "expected an OptionError";
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: expected Name=Value"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_ini_file("/nonexistent/x.ini", r), OptionError);
}

TEST(PovrayOptions, UnknownIniOptionIsAWarning) {
  const auto r = parse({"Frobnicate=3", "s.pov"});
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("Frobnicate"), std::string::npos);
}
