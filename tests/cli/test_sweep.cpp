// `vermeer sweep`: its parsing of --vary, the settings it applies, the
// files it writes, and the rates at which its measured error falls.

#include "process.hpp"
#include "sweep/povray_sweep.hpp"
#include "sweep/sweep_parameter.hpp"
#include "sweep/sweep_plot.hpp"
#include "sweep/sweep_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace vermeer;
using namespace vermeer::cli::sweep;

namespace {

std::string error_of(const std::string& vary) {
  try {
    parse_vary(vary);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepVary, ParsesAParameterAndItsValues) {
  const Curve c = parse_vary("spp=1,4,16,64,256");
  EXPECT_EQ(c.parameter, "spp");
  EXPECT_EQ(c.values, (std::vector<double>{1, 4, 16, 64, 256}));
  EXPECT_EQ(parse_vary("bailout=0.1,0.01").values, (std::vector<double>{0.1, 0.01}));
}

TEST(SweepVary, ApproximationsAreNamedChoices) {
  const Curve c = parse_vary("fresnel=schlick,exact");
  EXPECT_EQ(c.values, (std::vector<double>{0, 1}));
  EXPECT_EQ(to_string(Setting{"fresnel", 0}), "fresnel=schlick");
  EXPECT_EQ(reference_setting(c), (Setting{"fresnel", 1})) << "the exact equations are the reference";
  EXPECT_NE(error_of("fresnel=fast,exact").find("takes schlick or exact, got 'fast'"), std::string::npos);
  description::Scene scene;
  RenderOptions options;
  EXPECT_THROW(apply({"fresnel", 0}, scene, options), SweepError) << "nothing reflects by Fresnel's law";
  scene.objects.emplace_back();
  scene.objects.back().texture.edit().layers.emplace_back();
  scene.objects.back().texture.edit().layers.back().finish.reflection_fresnel = true;  // found in a lower layer too
  apply({"fresnel", 0}, scene, options);
  EXPECT_TRUE(scene.globals.schlick_fresnel);
  apply({"fresnel", 1}, scene, options);
  EXPECT_FALSE(scene.globals.schlick_fresnel);
}

TEST(SweepVary, BadInputIsAnErrorThatSaysWhy) {
  EXPECT_NE(error_of("spp").find("expected NAME=V1,V2"), std::string::npos);
  EXPECT_NE(error_of("colour=1,2").find("unknown parameter 'colour'"), std::string::npos);
  EXPECT_NE(error_of("colour=1,2").find("spp, random, grid"), std::string::npos) << "lists the known names";
  EXPECT_NE(error_of("spp=1,x,16").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(error_of("spp=1,,16").find("'' is not a number"), std::string::npos);
  EXPECT_NE(error_of("spp=1,3").find("square numbers"), std::string::npos);
  EXPECT_NE(error_of("depth=1,2.5").find("whole numbers"), std::string::npos);
  EXPECT_NE(error_of("area=0,2").find("whole numbers"), std::string::npos);
  EXPECT_NE(error_of("bailout=0.1,1.5").find("between 0 and 1"), std::string::npos);
  EXPECT_NE(error_of("spp=4,4").find("given twice"), std::string::npos);
  EXPECT_NE(error_of("spp=4").find("two values or more"), std::string::npos);
  EXPECT_NE(error_of("depth=1,inf").find("not a number"), std::string::npos);
  EXPECT_NE(error_of("dispersion=0,4").find("whole numbers"), std::string::npos);
}

TEST(SweepVary, TheReferenceIsAStepBeyondTheMostAccurateValue) {
  EXPECT_EQ(reference_setting(parse_vary("spp=1,4,16")), (Setting{"spp", 64}));
  EXPECT_EQ(reference_setting(parse_vary("random=4,16,8")), (Setting{"spp", 64})) << "the unbiased jittered one";
  EXPECT_EQ(reference_setting(parse_vary("grid=1,9")), (Setting{"spp", 36}));
  EXPECT_EQ(reference_setting(parse_vary("depth=1,2,5,10")), (Setting{"depth", 20}));
  EXPECT_EQ(reference_setting(parse_vary("area=2,4,8,16")), (Setting{"area", 32}));
  EXPECT_EQ(reference_setting(parse_vary("dispersion=2,7,14")), (Setting{"dispersion", 28}));
  EXPECT_EQ(reference_setting(parse_vary("bailout=0.1,0.01")), (Setting{"bailout", 0.001}));
}

Parameter given(const std::string& name, ParameterValue value) {
  Parameter p;
  p.name = name;
  p.value = std::move(value);
  p.given = true;
  return p;
}

const Parameter* find(const description::PluginCall& call, const std::string& name) {
  for (const Parameter& p : call.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

TEST(SweepApply, EachSettingChangesWhatItNames) {
  description::Scene scene;
  scene.lights.resize(2);
  scene.lights[0].emitter.keyword = "point";
  scene.lights[0].emitter.parameters = {given("area_size1", 3.0), given("area_size2", 5.0)};
  scene.lights[1].emitter.keyword = "point";  // a point light stays one
  RenderOptions options;
  apply({"area", 8}, scene, options);
  EXPECT_EQ(std::get<double>(find(scene.lights[0].emitter, "area_size1")->value), 8.0);
  EXPECT_EQ(std::get<double>(find(scene.lights[0].emitter, "area_size2")->value), 8.0);
  EXPECT_EQ(find(scene.lights[1].emitter, "area_size1"), nullptr);

  apply({"depth", 7}, scene, options);
  EXPECT_EQ(scene.globals.max_trace_level, 7);
  apply({"bailout", 0.05}, scene, options);
  EXPECT_EQ(scene.globals.adc_bailout, 0.05);

  apply({"grid", 25}, scene, options);
  EXPECT_EQ(options.samples_per_pixel, 25);
  EXPECT_EQ(options.antialias_jitter, 0.0);
  EXPECT_FALSE(options.independent_samples);
  apply({"random", 7}, scene, options);
  EXPECT_EQ(options.samples_per_pixel, 7);
  EXPECT_TRUE(options.independent_samples);
  apply({"spp", 16}, scene, options);
  EXPECT_EQ(options.antialias_jitter, 1.0);
  EXPECT_FALSE(options.independent_samples);

  scene.camera.projection.keyword = "perspective";
  EXPECT_THROW(apply({"blur", 8}, scene, options), SweepError) << "no aperture";
  scene.camera.projection.parameters = {given("aperture", 0.4), given("blur_samples", 4.0)};
  apply({"blur", 32}, scene, options);
  EXPECT_EQ(std::get<double>(find(scene.camera.projection, "blur_samples")->value), 32.0);
  EXPECT_EQ(std::get<double>(find(scene.camera.projection, "blur_samples_2")->value), 32.0) << "exactly N, not adaptive";

  EXPECT_THROW(apply({"glossy", 8}, scene, options), SweepError) << "no object, so nothing glossy";
  EXPECT_THROW(apply({"dispersion", 8}, scene, options), SweepError) << "no object, so nothing disperses";
  scene.objects.resize(2);
  scene.objects[1].interior.dispersion = 1.1;
  apply({"dispersion", 12}, scene, options);
  EXPECT_EQ(scene.objects[0].interior.dispersion_samples, 7) << "no dispersion: left as it was";
  EXPECT_EQ(scene.objects[1].interior.dispersion_samples, 12);
  description::Scene rgb = scene;
  apply({"dispersion", 1}, rgb, options);
  EXPECT_EQ(rgb.objects[1].interior.dispersion, 1.0) << "one band: the RGB render, dispersion ignored";
  description::Scene no_area;
  EXPECT_THROW(apply({"area", 8}, no_area, options), SweepError);
}

TEST(SweepPlot, OneCurvePerParameterAndEveryPlaceablePoint) {
  std::vector<SweepRow> rows;
  for (double v : {1.0, 4.0, 16.0}) rows.push_back(SweepRow{"vermeer", "spp", v, "", 0.01 * v, 0.1 / std::sqrt(v)});
  for (double v : {1.0, 2.0}) rows.push_back(SweepRow{"vermeer", "depth", v, "", 0.02, v == 1 ? 0.05 : 0.0});
  rows.push_back(SweepRow{"povray", "+R", 4, "", 0.03, 0.04});
  const Plot plot = sweep_plot("t", rows);
  ASSERT_EQ(plot.curves.size(), 3u);
  EXPECT_EQ(plot.curves[2].name, "povray +R");
  EXPECT_TRUE(plot.curves[2].dashed);
  const std::string svg = plot_svg(plot);
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<polyline"), 3u);
  EXPECT_EQ(count("<circle"), 5u) << "the RMSE of 0 has no place on a log axis";
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
  const FloatImage png = plot_image(plot);
  EXPECT_EQ(png.channels, 3);
  EXPECT_EQ(png.pixels.size(), static_cast<size_t>(png.width) * png.height * 3);
  size_t coloured = 0;  // the curves are drawn: pixels neither white nor grey
  for (size_t i = 0; i < png.pixels.size(); i += 3)
    if (std::abs(png.pixels[i] - png.pixels[i + 2]) > 0.3) ++coloured;
  EXPECT_GT(coloured, 500u);
}

TEST(SweepReport, TheCsvHasAHeaderAndOneLinePerRowWithItsFields) {
  SweepRow row{"vermeer", "spp", 16, "spp=16", 0.5, 0.01};
  row.estimated_rmse = 0.02;
  row.image = "images/spp-16.png";
  row.reference = "vermeer at spp=64";
  SweepRow second = row;
  second.estimated_rmse.reset();
  const std::string csv = sweep_csv({row, second});
  std::istringstream lines(csv);
  std::string header, a, b, extra;
  std::getline(lines, header);
  std::getline(lines, a);
  std::getline(lines, b);
  EXPECT_FALSE(std::getline(lines, extra));
  EXPECT_EQ(header.substr(0, 40), "renderer,parameter,value,settings,second");
  EXPECT_EQ(a, "vermeer,spp,16,spp=16,0.5,0.01,0.02,0,0,0,images/spp-16.png,vermeer at spp=64");
  EXPECT_EQ(b, "vermeer,spp,16,spp=16,0.5,0.01,,0,0,0,images/spp-16.png,vermeer at spp=64");
}

TEST(PovraySweep, EachCurveHasPovRaysOwnSettingsWhereItHasThem) {
  const PovrayCurves spp = povray_curves(parse_vary("spp=1,4,16,64,256"));
  ASSERT_EQ(spp.curves.size(), 2u) << "+R grids and +A thresholds";
  ASSERT_EQ(spp.curves[0].size(), 4u) << "256 samples would need +R16, past POV-Ray's 9";
  EXPECT_EQ(spp.curves[0][2].switches, (std::vector<std::string>{"+A0.0", "+AM1", "+R4", "+J"}));
  EXPECT_EQ(spp.curves[0][2].value, 16);
  EXPECT_EQ(spp.reference.switches[2], "+R9");
  EXPECT_EQ(povray_curves(parse_vary("grid=1,4")).curves[0][1].switches.back(), "-J");
  const PovrayCurves depth = povray_curves(parse_vary("depth=1,5"));
  ASSERT_EQ(depth.curves.size(), 1u);
  EXPECT_EQ(depth.curves[0][1].global_settings, "max_trace_level 5");
  EXPECT_EQ(depth.reference.global_settings, "max_trace_level 10");
  EXPECT_EQ(povray_curves(parse_vary("bailout=0.1,0.01")).reference.global_settings, "adc_bailout 0.001");
  for (const char* none : {"area=2,4", "blur=4,8", "random=1,4", "glossy=2,4", "fresnel=schlick,exact"})
    EXPECT_TRUE(povray_curves(parse_vary(none)).curves.empty()) << none;
}

TEST(PovraySweep, ReadsPovRaysTraceTime) {
  EXPECT_DOUBLE_EQ(povray_trace_seconds("Render Time:\n  Photon Time:      No photons\n"
                                        "  Trace Time:       0 hours  0 minutes  1 seconds (1.234 seconds)\n"),
                   1.234);
  EXPECT_LT(povray_trace_seconds("no statistics"), 0);
}

// ---- end to end ---------------------------------------------------------

class SweepCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("vermeer-sweep-" + std::string(info->name()) + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  cli::ProcessResult vermeer(std::vector<std::string> args) {
    args.insert(args.begin(), VERMEER_EXECUTABLE);
    return cli::run_process(args, dir_, std::chrono::seconds(120));
  }
  /// sweep.csv's rows as maps from column to field (no quoted fields here).
  std::vector<std::map<std::string, std::string>> csv(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::vector<std::string> columns;
    std::vector<std::map<std::string, std::string>> rows;
    auto split = [](const std::string& s) {
      std::vector<std::string> out;
      std::stringstream ss(s);
      std::string f;
      while (std::getline(ss, f, ',')) out.push_back(f);
      if (!s.empty() && s.back() == ',') out.push_back("");
      return out;
    };
    if (std::getline(in, line)) columns = split(line);
    while (std::getline(in, line)) {
      const auto fields = split(line);
      std::map<std::string, std::string> row;
      for (size_t i = 0; i < columns.size() && i < fields.size(); ++i) row[columns[i]] = fields[i];
      rows.push_back(row);
    }
    return rows;
  }
  /// The least-squares slope of log RMSE against log value, over one curve.
  static double slope(const std::vector<std::map<std::string, std::string>>& rows, const std::string& parameter) {
    std::vector<double> xs, ys;
    for (const auto& r : rows)
      if (r.at("parameter") == parameter) {
        xs.push_back(std::log(std::stod(r.at("value"))));
        ys.push_back(std::log(std::stod(r.at("rmse"))));
      }
    double mx = 0, my = 0;
    for (size_t i = 0; i < xs.size(); ++i) mx += xs[i] / xs.size(), my += ys[i] / ys.size();
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < xs.size(); ++i) sxy += (xs[i] - mx) * (ys[i] - my), sxx += (xs[i] - mx) * (xs[i] - mx);
    return sxy / sxx;
  }
  fs::path dir_;
};

// A view filled by a plane of continuous, piecewise-linear bands: each
// pixel's integrand is Lipschitz, where jittered strata converge as N^-1
// (variance O(N^-1-2/d), d = 2; Mitchell, "Consequences of stratified
// sampling in graphics", SIGGRAPH 1996) and independent samples as N^-1/2.
const char* kSmooth = R"(#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-1> look_at 0 }
light_source { <0,0,-10> color rgb 1 shadowless }
plane { z, 0 pigment { gradient <1,0.7,0> color_map { [0 rgb 0] [0.5 rgb 1] [1 rgb 0] } scale 0.07 }
        finish { ambient 1 diffuse 0 } }
)";

// Flat discs against black: the error is all at the edges, where strata
// converge as N^-3/4 (variance O(N^-1-1/d)) and independent samples still
// as N^-1/2.
const char* kEdges = R"(#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-4> look_at 0 }
light_source { <0,0,-10> color rgb 1 shadowless }
#for (I, 0, 11)
  sphere { <mod(I,4)-1.5, div(I,4)-1, 0>, 0.35 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
#end
)";

TEST_F(SweepCommand, WritesOneCsvRowPerSettingThePlotsAndThePage) {
  write("s.pov", kEdges);
  const auto r = vermeer({"sweep", "s.pov", "--vary", "spp=1,4,16", "--vary", "depth=1,2,5,10", "+W32", "+H24",
                          "-o", "out", "-q", "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv(dir_ / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), 7u);
  std::vector<std::string> settings;
  for (const auto& row : rows) {
    settings.push_back(row.at("settings"));
    EXPECT_GT(std::stod(row.at("seconds")), 0.0);
    EXPECT_GE(std::stod(row.at("rmse")), 0.0);
    EXPECT_TRUE(fs::exists(dir_ / "out" / row.at("image"))) << row.at("image");
    EXPECT_EQ(std::stoul(row.at("camera_rays")) % (32u * 24u), 0u);
  }
  EXPECT_EQ(settings, (std::vector<std::string>{"spp=1", "spp=4", "spp=16", "depth=1", "depth=2", "depth=5", "depth=10"}));
  EXPECT_EQ(rows[0].at("reference"), "vermeer at spp=64");
  EXPECT_EQ(rows[0].at("estimated_rmse"), "") << "one sample a pixel says nothing of its variance";
  EXPECT_NE(rows[1].at("estimated_rmse"), "");
  EXPECT_EQ(std::stoul(rows[2].at("camera_rays")), 16u * 32u * 24u);
  EXPECT_EQ(rows[3].at("reference"), "vermeer at depth=20");
  for (const char* file : {"sweep.svg", "sweep.png", "index.html", "images/reference-spp-64.png"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / file)) << file;
  std::ifstream html(dir_ / "out" / "index.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("<img src=\"sweep.svg\""), std::string::npos);
  EXPECT_NE(page.find("images/spp-16.png"), std::string::npos);
  // Nothing in this scene reflects: depth buys nothing, exactly.
  for (size_t i = 3; i < rows.size(); ++i) EXPECT_EQ(std::stod(rows[i].at("rmse")), 0.0);
}

TEST_F(SweepCommand, ErrorFallsAtTheRateEachSamplerPromises) {
  write("smooth.pov", kSmooth);
  write("edges.pov", kEdges);
  for (const char* scene : {"smooth", "edges"}) {
    const auto r = vermeer({"sweep", std::string(scene) + ".pov", "--vary", "spp=4,16,64,256", "--vary",
                            "random=4,16,64,256", "+W48", "+H36", "-o", scene, "-q", "--threads", "2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto smooth = csv(dir_ / "smooth" / "sweep.csv");
  const auto edges = csv(dir_ / "edges" / "sweep.csv");
  ASSERT_EQ(smooth.size(), 8u);
  ASSERT_EQ(edges.size(), 8u);
  // Measured: random -0.49 and -0.51, strata -0.98 (smooth) and -0.73
  // (edges). Tolerances: 0.1 on the N^-1/2 rate; the strata's slopes must
  // lie nearer their own rate than N^-1/2.
  EXPECT_NEAR(slope(smooth, "random"), -0.5, 0.1);
  EXPECT_NEAR(slope(edges, "random"), -0.5, 0.1);
  EXPECT_LT(slope(smooth, "spp"), -0.85);
  EXPECT_NEAR(slope(edges, "spp"), -0.75, 0.12);
  // At every count the strata beat independent samples.
  for (const auto* rows : {&smooth, &edges})
    for (size_t i = 0; i < 4; ++i)
      EXPECT_LT(std::stod((*rows)[i].at("rmse")), std::stod((*rows)[i + 4].at("rmse")));
}

TEST_F(SweepCommand, BadVaryInputIsAUsageErrorAndWritesNothing) {
  write("s.pov", kEdges);
  for (const std::vector<std::string>& vary :
       {std::vector<std::string>{"--vary", "spp=1,3"}, {"--vary", "sharpness=1,2"}, {"--vary", "depth=a,b"},
        {"--vary", "spp=1,4", "--vary", "spp=16,64"}}) {
    std::vector<std::string> args = {"sweep", "s.pov", "-o", "out", "+W8", "+H6"};
    args.insert(args.end(), vary.begin(), vary.end());
    const auto r = vermeer(args);
    EXPECT_EQ(r.exit_code, 2) << vary[1];
    EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "sweep.csv"));
  }
  // A setting the scene has nothing for.
  const auto r = vermeer({"sweep", "s.pov", "--vary", "area=2,4", "-o", "out", "+W8", "+H6"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no area light"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "sweep.csv"));
  // No --vary at all.
  EXPECT_EQ(vermeer({"sweep", "s.pov"}).exit_code, 2);
}

// Two mirrors facing each other, a ball between: each trace level adds a
// visible reflection, so the depth curve falls step by step.
const char* kMirrors = R"(#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -3> look_at <0, 0.3, 0> }
light_source { <2, 4, -3> color rgb 1 }
plane { z, 2 pigment { rgb 0.2 } finish { reflection 0.8 } }
plane { z, -4 pigment { rgb 0.2 } finish { reflection 0.8 } }
plane { y, -1 pigment { checker rgb 1 rgb 0.1 } }
sphere { <0, 0.3, 0>, 0.8 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 } }
)";

TEST_F(SweepCommand, PovRaysDepthCurveMeetsVermeersWhereTheImagesMatch) {
  write("m.pov", kMirrors);
  const auto r = vermeer({"sweep", "m.pov", "--vary", "depth=1,2,3,5", "--povray", "+W48", "+H36", "-o", "out", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv(dir_ / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), 8u);
  for (size_t i = 0; i < 4; ++i) {
    const auto& v = rows[i];
    const auto& p = rows[i + 4];
    EXPECT_EQ(v.at("renderer"), "vermeer");
    EXPECT_EQ(p.at("renderer"), "povray");
    EXPECT_EQ(p.at("settings"), "global_settings { max_trace_level " + v.at("value") + " }");
    EXPECT_EQ(p.at("reference"), "POV-Ray at max_trace_level 10");
    EXPECT_TRUE(fs::exists(dir_ / "out" / p.at("image"))) << p.at("image");
    // Each measured against its own depth-10 render, the two renderers'
    // errors agree (measured: 0.163888 / 0.163889, 0.104021 / 0.10402,
    // 0.0613268 / 0.0613276, 0.0264813 / 0.0264822; bound 1 %).
    const double a = std::stod(v.at("rmse")), b = std::stod(p.at("rmse"));
    EXPECT_NEAR(a, b, 0.01 * b) << "depth " << v.at("value");
  }
  EXPECT_GT(std::stod(rows[0].at("rmse")), 2 * std::stod(rows[2].at("rmse"))) << "depth buys error here";
}

TEST_F(SweepCommand, AGivenReferenceMustMatchTheImageSize) {
  write("s.pov", kEdges);
  ASSERT_EQ(vermeer({"render", "s.pov", "+W16", "+H12", "-o", "ref.exr", "-q", "--spp", "64"}).exit_code, 0);
  const auto ok = vermeer({"sweep", "s.pov", "--vary", "spp=1,4", "--reference", "ref.exr", "+W16", "+H12", "-o", "a", "-q"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto rows = csv(dir_ / "a" / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("reference"), "ref.exr");
  EXPECT_GT(std::stod(rows[0].at("rmse")), std::stod(rows[1].at("rmse")));
  const auto bad = vermeer({"sweep", "s.pov", "--vary", "spp=1,4", "--reference", "ref.exr", "+W20", "+H12", "-o", "b"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("16 x 12"), std::string::npos) << bad.err;
}

}  // namespace
