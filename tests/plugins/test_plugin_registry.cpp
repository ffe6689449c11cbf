// The plugin registry against plugins built only for these tests
// (tests/plugins/test_plugins/): loading, refusing, creating, reporting.

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/plugin_registry.hpp>

#include <gtest/gtest.h>

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace vermeer {
namespace {

namespace fs = std::filesystem;

const fs::path kGood = VERMEER_TEST_PLUGIN_DIR;
const fs::path kBad = VERMEER_TEST_BAD_PLUGIN_DIR;
const fs::path kDuplicate = VERMEER_TEST_DUPLICATE_PLUGIN_DIR;

const std::string kAbi = std::to_string(VERMEER_PLUGIN_ABI_VERSION);
const std::string kNextAbi = std::to_string(VERMEER_PLUGIN_ABI_VERSION + 1);

std::string plugin_name(const fs::path& file) {
  return "plugin " + file.filename().string() + " (" + file.string() + ")";
}

SourceLocation at(int line, int column) { return SourceLocation{"scene.pov", line, column}; }

Parameter given(std::string name, ParameterValue value, int line, int column) {
  return Parameter{std::move(name), std::move(value), at(line, column), true, false};
}

description::PluginCall call(std::string keyword, std::vector<Parameter> parameters) {
  return description::PluginCall{std::move(keyword), at(2, 1), std::move(parameters)};
}

// Runs f, which must throw KernelError; returns it for the caller to check.
KernelError kernel_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const KernelError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a KernelError";
  return KernelError("<nothing thrown>");
}

// The test plugins export counters beside their entry point. RTLD_NOLOAD
// finds the copy the registry loaded (and fails if none is loaded), so
// this also shows whether the registry still holds the library.
class LoadedLibrary {
 public:
  explicit LoadedLibrary(const fs::path& file) : handle_(dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD)) {}
  ~LoadedLibrary() {
    if (handle_) dlclose(handle_);
  }
  LoadedLibrary(const LoadedLibrary&) = delete;
  LoadedLibrary& operator=(const LoadedLibrary&) = delete;
  bool loaded() const { return handle_ != nullptr; }
  int call_int(const char* name) const {
    auto f = reinterpret_cast<int (*)()>(dlsym(handle_, name));
    return f ? f() : -1000;
  }
  std::string call_text(const char* name) const {
    auto f = reinterpret_cast<const char* (*)()>(dlsym(handle_, name));
    return f ? f() : "<no such function>";
  }

 private:
  void* handle_;
};

bool is_loaded(const fs::path& file) { return LoadedLibrary(file).loaded(); }

class Registry : public ::testing::Test {
 protected:
  void SetUp() override { registry.load_directory(kGood); }
  PluginRegistry registry;
};

// --- loading ---------------------------------------------------------------

TEST_F(Registry, CatalogHoldsEveryPluginOfTheFolderWithItsDeclaration) {
  const PluginCatalog& catalog = registry.catalog();
  ASSERT_EQ(catalog.plugins.size(), 6u);
  // load_directory sorts by file name.
  std::vector<std::string> keywords;
  for (const auto& p : catalog.plugins) keywords.push_back(p.keyword);
  EXPECT_EQ(keywords, (std::vector<std::string>{"test_ball", "test_cam", "test_ignore", "test_lamp", "test_reject",
                                                "test_throw"}));
  EXPECT_EQ(catalog.find(VM_PLUGIN_CAMERA, "test_cam")->file, (kGood / "test_cam.so").string());
  EXPECT_NE(catalog.find(VM_PLUGIN_LIGHT, "test_lamp"), nullptr);
  EXPECT_EQ(catalog.find(VM_PLUGIN_CAMERA, "test_ball"), nullptr);  // kind is part of the key

  const PluginDeclaration* ball = catalog.find(VM_PLUGIN_PRIMITIVE, "test_ball");
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(ball->summary, "a ball for the loader's tests");
  EXPECT_EQ(ball->file, (kGood / "test_ball.so").string());
  ASSERT_EQ(ball->parameters.size(), 6u);
  const auto& center = ball->parameters[0];
  EXPECT_EQ(center.name, "center");
  EXPECT_EQ(center.type, VM_PARAM_VECTOR);
  EXPECT_TRUE(center.positional);
  EXPECT_TRUE(center.required);
  EXPECT_EQ(center.description, "centre of the ball");
  const auto& radius = ball->parameters[1];
  EXPECT_TRUE(radius.positional);
  EXPECT_FALSE(radius.required);
  EXPECT_EQ(radius.default_value, ParameterValue(1.0));
  const auto& depth = ball->parameters[2];
  EXPECT_EQ(depth.type, VM_PARAM_INT);
  EXPECT_FALSE(depth.positional);
  EXPECT_EQ(depth.default_value, ParameterValue(3.0));
  EXPECT_EQ(ball->parameters[3].default_value, ParameterValue(false));
  EXPECT_EQ(ball->parameters[4].default_value, ParameterValue(Color5{0.5, 0.25, 0, 0, 0}));
  EXPECT_EQ(ball->parameters[5].default_value, ParameterValue(std::string("plain")));
}

TEST(RegistryLoading, RefusesAnotherAbiVersionNamingTheFileAndBothVersions) {
  PluginRegistry registry;
  const fs::path file = kBad / "bad_abi.so";
  const KernelError e = kernel_error([&] { registry.load_file(file); });
  EXPECT_EQ(std::string(e.what()), plugin_name(file) + " was built for plugin ABI version " + kNextAbi +
                                       ", but this Vermeer needs ABI version " + kAbi +
                                       "; rebuild the plugin against this Vermeer's SDK");
  EXPECT_TRUE(registry.catalog().plugins.empty());
  EXPECT_FALSE(is_loaded(file));  // refused libraries are closed again
}

TEST(RegistryLoading, RefusesALibraryWithoutTheEntrySymbolQuotingDlerror) {
  PluginRegistry registry;
  const fs::path file = kBad / "no_entry.so";
  const std::string message = kernel_error([&] { registry.load_file(file); }).what();
  const std::string expected =
      plugin_name(file) + " is not a Vermeer plugin: it has no entry point 'vermeer_plugin_descriptor' (";
  EXPECT_EQ(message.substr(0, expected.size()), expected) << message;
  EXPECT_NE(message.find("undefined symbol: vermeer_plugin_descriptor"), std::string::npos) << message;
  EXPECT_TRUE(registry.catalog().plugins.empty());
}

class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "vermeer-plugins-XXXXXX").string();
    path_ = mkdtemp(pattern.data()) ? fs::path(pattern) : fs::path();
  }
  ~TemporaryFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path_ / name) << text; }

 private:
  fs::path path_;
};

TEST(RegistryLoading, RefusesAFileThatIsNotALibraryQuotingDlerror) {
  TemporaryFolder folder;
  folder.write("garbage.so", "this is not an ELF file\n");
  PluginRegistry registry;
  const fs::path file = folder.path() / "garbage.so";
  const std::string message = kernel_error([&] { registry.load_file(file); }).what();
  const std::string expected = "cannot load " + plugin_name(file) + ": " + file.string() + ": ";
  EXPECT_EQ(message.substr(0, expected.size()), expected) << message;
  EXPECT_GT(message.size(), expected.size()) << "dlerror() text missing: " << message;
}

TEST(RegistryLoading, RefusesAMissingFile) {
  PluginRegistry registry;
  const fs::path file = kGood / "no_such_plugin.so";
  const std::string message = kernel_error([&] { registry.load_file(file); }).what();
  EXPECT_EQ(message, "cannot load " + plugin_name(file) + ": " + file.string() +
                         ": cannot open shared object file: No such file or directory");
}

struct InvalidCase {
  const char* file;
  const char* why;
};

TEST(RegistryLoading, RefusesDefectiveDescriptorsSayingWhy) {
  const InvalidCase cases[] = {
      {"invalid_null_keyword.so", "its descriptor has no keyword"},
      {"invalid_bad_keyword.so", "keyword 'two words' is not an identifier"},
      {"invalid_bad_kind.so", "'test_invalid' has unknown kind 7"},
      {"invalid_bad_type.so", "'test_invalid' parameter 'b' has unknown type 42"},
      {"invalid_positional_after_named.so",
       "'test_invalid' positional parameter 'c' comes after named parameter 'b'; positional parameters must come "
       "first"},
      {"invalid_duplicate_param.so", "'test_invalid' declares parameter 'a' twice"},
      {"invalid_required_after_optional.so",
       "'test_invalid' required positional parameter 'b' follows optional positional parameter 'a'"},
      {"invalid_fractional_int.so",
       "'test_invalid' parameter 'steps' is an int but its default 2.5 is not a whole number"},
      {"invalid_no_create.so", "'test_invalid' has no create function"},
      {"invalid_no_destroy.so", "'test_invalid' has no destroy function"},
  };
  for (const auto& c : cases) {
    PluginRegistry registry;
    const fs::path file = kBad / c.file;
    const KernelError e = kernel_error([&] { registry.load_file(file); });
    EXPECT_EQ(std::string(e.what()), plugin_name(file) + ": " + c.why);
    EXPECT_TRUE(registry.catalog().plugins.empty()) << c.file;
  }
}

TEST(RegistryLoading, TwoPluginsWithOneKeywordNameBothFiles) {
  PluginRegistry registry;
  const KernelError e = kernel_error([&] { registry.load_directory(kDuplicate); });
  // Sorted loading makes dup_a the first and dup_b the one refused.
  EXPECT_EQ(std::string(e.what()), plugin_name(kDuplicate / "dup_b.so") + " declares primitive 'test_dup', which " +
                                       plugin_name(kDuplicate / "dup_a.so") + " already declared");
  ASSERT_EQ(registry.catalog().plugins.size(), 1u);
  EXPECT_EQ(registry.catalog().plugins[0].file, (kDuplicate / "dup_a.so").string());
}

TEST(RegistryLoading, LoadingTheSameFileTwiceIsHarmless) {
  PluginRegistry registry;
  registry.load_file(kGood / "test_ball.so");
  registry.load_file(kGood / ".." / "good" / "test_ball.so");  // another spelling of the same file
  registry.load_directory(kGood);
  EXPECT_EQ(registry.catalog().plugins.size(), 6u);
}

TEST(RegistryLoading, FolderLoadsOnlyRegularSoFiles) {
  TemporaryFolder folder;
  fs::copy_file(kGood / "test_ball.so", folder.path() / "test_ball.so");
  // Each of these would fail to load as a plugin if the loader tried.
  folder.write("README.txt", "not a plugin\n");
  folder.write("garbage.so.1", "not a plugin\n");
  folder.write("garbage.so.bak", "not a plugin\n");
  fs::create_directory(folder.path() / "folder.so");
  fs::create_symlink(folder.path() / "missing-target", folder.path() / "dangling.so");

  PluginRegistry registry;
  registry.load_directory(folder.path());
  ASSERT_EQ(registry.catalog().plugins.size(), 1u);
  EXPECT_EQ(registry.catalog().plugins[0].keyword, "test_ball");
  EXPECT_EQ(registry.catalog().plugins[0].file, (folder.path() / "test_ball.so").string());
}

TEST(RegistryLoading, MissingFolderIsSkippedButAFileIsNotAFolder) {
  PluginRegistry registry;
  EXPECT_NO_THROW(registry.load_directory(kGood / "no-such-folder"));
  EXPECT_TRUE(registry.catalog().plugins.empty());
  const fs::path file = kGood / "test_ball.so";
  EXPECT_EQ(std::string(kernel_error([&] { registry.load_directory(file); }).what()),
            "plugin folder " + file.string() + " is not a folder");
}

TEST(RegistryLoading, DestructorClosesTheLibraries) {
  const fs::path file = kGood / "test_ball.so";
  {
    PluginRegistry registry;
    registry.load_file(file);
    EXPECT_TRUE(is_loaded(file));
  }
  EXPECT_FALSE(is_loaded(file));
}

// --- default search path ---------------------------------------------------

class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~ScopedEnvironment() {
    if (had_) setenv(name_, old_.c_str(), 1);
    else unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

/// A fake prefix: <root>/bin/vermeer with the given plugin folders made.
struct FakePrefix {
  explicit FakePrefix(bool build_tree, bool install) {
    root = fs::temp_directory_path() / ("vermeer-prefix-" + std::to_string(getpid()) + "-" +
                                        std::to_string(build_tree) + std::to_string(install));
    fs::remove_all(root);
    fs::create_directories(root / "bin");
    if (build_tree) fs::create_directories(root / "bin" / "plugins");
    if (install) fs::create_directories(installed());
  }
  ~FakePrefix() { fs::remove_all(root); }
  fs::path executable() const { return root / "bin" / "vermeer"; }
  /// The install layout's plugin folder (the libdir as configured).
  fs::path installed() const { return (root / "bin" / VERMEER_TEST_PLUGIN_DIR_FROM_BIN).lexically_normal(); }
  fs::path root;
};

TEST(DefaultSearchPath, PrefersTheFolderBesideTheExecutable) {
  ScopedEnvironment env("VERMEER_PLUGIN_PATH", nullptr);
  FakePrefix prefix(true, true);
  const auto path = PluginRegistry::default_search_path(prefix.executable());
  const std::vector<fs::path> expected{(prefix.root / "bin" / "plugins").lexically_normal()};
  EXPECT_EQ(path, expected);
}

TEST(DefaultSearchPath, ThenTheInstallLayoutBesideTheExecutable) {
  ScopedEnvironment env("VERMEER_PLUGIN_PATH", nullptr);
  FakePrefix prefix(false, true);
  const auto path = PluginRegistry::default_search_path(prefix.executable());
  const std::vector<fs::path> expected{prefix.installed()};
  EXPECT_EQ(path, expected);
}

TEST(DefaultSearchPath, WhenNoBuiltInFolderExistsTheFirstCandidateIsListed) {
  ScopedEnvironment env("VERMEER_PLUGIN_PATH", nullptr);
  if (fs::is_directory(VERMEER_TEST_INSTALL_PLUGIN_DIR)) GTEST_SKIP() << "an install exists at " << VERMEER_TEST_INSTALL_PLUGIN_DIR;
  FakePrefix prefix(false, false);
  const auto path = PluginRegistry::default_search_path(prefix.executable());
  const std::vector<fs::path> expected{(prefix.root / "bin" / "plugins").lexically_normal()};
  EXPECT_EQ(path, expected);
}

TEST(DefaultSearchPath, AppendsEachEntryOfTheEnvironmentWithoutDuplicates) {
  FakePrefix prefix(true, false);
  const std::string beside = (prefix.root / "bin" / "plugins").string();
  ScopedEnvironment env("VERMEER_PLUGIN_PATH", ("/a/plugins::/b/more/:/a/plugins:" + beside).c_str());
  const auto path = PluginRegistry::default_search_path(prefix.executable());
  const std::vector<fs::path> expected{fs::path(beside).lexically_normal(), "/a/plugins", "/b/more"};
  EXPECT_EQ(path, expected);
}

TEST(DefaultSearchPath, ABareProgramNameIsResolvedThroughTheRunningBinary) {
  ScopedEnvironment env("VERMEER_PLUGIN_PATH", nullptr);
  const auto path = PluginRegistry::default_search_path("vermeer");
  ASSERT_FALSE(path.empty());
  const fs::path self = fs::read_symlink("/proc/self/exe");
  EXPECT_EQ(path.front(), self.parent_path() / "plugins");
}

// --- creating objects --------------------------------------------------------

TEST_F(Registry, CreatesThroughThePluginFillingDefaults) {
  LoadedLibrary ball(kGood / "test_ball.so");
  ASSERT_TRUE(ball.loaded());
  const int created_before = ball.call_int("test_ball_created_objects");
  {
    auto object = registry.create_primitive(
        call("test_ball", {given("center", Vec3(1, 2, 3), 2, 12), given("radius", 2.0, 2, 23)}));
    ASSERT_NE(object, nullptr);
    EXPECT_EQ(object->bounds().lower, Vec3(-1, 0, 1));
    EXPECT_EQ(object->bounds().upper, Vec3(3, 4, 5));
    EXPECT_EQ(ball.call_text("test_ball_last_seen"),
              "center=<1,2,3> radius=2 depth=3 hollow=0 tint=<0.5,0.25,0,0,0> label=plain given=center,radius");
    EXPECT_EQ(ball.call_int("test_ball_live_objects"), 1);
    EXPECT_EQ(ball.call_int("test_ball_created_objects"), created_before + 1);
  }
  EXPECT_EQ(ball.call_int("test_ball_live_objects"), 0);  // the plugin's destroy() ran
}

TEST_F(Registry, GivenValuesReachThePluginTyped) {
  LoadedLibrary ball(kGood / "test_ball.so");
  auto object = registry.create_primitive(call(
      "test_ball", {given("center", Vec3(0), 2, 12), given("depth", 7.0, 3, 5), given("hollow", true, 4, 5),
                    given("tint", Color5{0.1, 0.2, 0.3, 0.4, 0.5}, 5, 5), given("label", std::string("gold"), 6, 5)}));
  EXPECT_EQ(ball.call_text("test_ball_last_seen"),
            "center=<0,0,0> radius=1 depth=7 hollow=1 tint=<0.1,0.2,0.3,0.4,0.5> label=gold "
            "given=center,depth,hollow,tint,label");
}

TEST_F(Registry, PromotesAsTheAbiDocuments) {
  LoadedLibrary ball(kGood / "test_ball.so");
  // float -> vector, vector -> colour (filter and transmit 0), float -> bool.
  auto object = registry.create_primitive(call(
      "test_ball", {given("center", 2.0, 2, 12), given("tint", Vec3(1, 0.5, 0), 3, 5), given("hollow", 1.0, 4, 5)}));
  EXPECT_EQ(ball.call_text("test_ball_last_seen"),
            "center=<2,2,2> radius=1 depth=3 hollow=1 tint=<1,0.5,0,0,0> label=plain given=center,hollow,tint");
}

TEST_F(Registry, MistypedValuesAreReportedAtTheValue) {
  struct Case {
    Parameter parameter;
    const char* message;
  };
  const Case cases[] = {
      {given("center", std::string("up"), 3, 14), "test_ball: parameter 'center' must be a vector, not a string"},
      {given("radius", Vec3(1), 3, 15), "test_ball: parameter 'radius' must be a float, not a vector"},
      {given("depth", 2.5, 3, 16), "test_ball: parameter 'depth' must be a whole number, not 2.5"},
      {given("depth", 1e12, 3, 17), "test_ball: parameter 'depth' is out of range for an int: 1e+12"},
      {given("depth", true, 3, 18), "test_ball: parameter 'depth' must be a whole number, not a boolean"},
      {given("hollow", std::string("yes"), 3, 19), "test_ball: parameter 'hollow' must be a boolean, not a string"},
      {given("tint", 0.5, 3, 20), "test_ball: parameter 'tint' must be a colour, not a float"},
      {given("label", 3.0, 3, 21), "test_ball: parameter 'label' must be a string, not a float"},
  };
  for (const auto& c : cases) {
    std::vector<Parameter> parameters{given("center", Vec3(0), 2, 12)};
    if (c.parameter.name == "center") parameters.clear();
    parameters.push_back(c.parameter);
    const KernelError e = kernel_error([&] { registry.create_primitive(call("test_ball", parameters)); });
    EXPECT_EQ(std::string(e.what()), c.message);
    EXPECT_EQ(to_string(e.where()), to_string(c.parameter.where));
  }
}

TEST_F(Registry, UnknownParameterIsReportedAtItsPosition) {
  const KernelError e = kernel_error([&] {
    registry.create_primitive(call("test_ball", {given("center", Vec3(0), 2, 12), given("colour", 1.0, 3, 7)}));
  });
  EXPECT_EQ(std::string(e.what()),
            "test_ball: unknown parameter 'colour' (it takes center, radius, depth, hollow, tint, label)");
  EXPECT_EQ(to_string(e.where()), "scene.pov:3:7");
}

TEST_F(Registry, MissingRequiredParameterIsReportedAtTheCall) {
  const KernelError e =
      kernel_error([&] { registry.create_primitive(call("test_ball", {given("radius", 2.0, 2, 12)})); });
  EXPECT_EQ(std::string(e.what()), "test_ball: missing required parameter 'center'");
  EXPECT_EQ(to_string(e.where()), "scene.pov:2:1");
}

TEST_F(Registry, UnknownKeywordIsReportedAtTheCallAndKindMatters) {
  KernelError e = kernel_error([&] { registry.create_primitive(call("no_such_shape", {})); });
  EXPECT_EQ(std::string(e.what()), "unknown primitive 'no_such_shape': no loaded plugin declares it");
  EXPECT_EQ(to_string(e.where()), "scene.pov:2:1");
  e = kernel_error([&] { registry.create_camera(call("test_ball", {given("center", Vec3(0), 2, 12)})); });
  EXPECT_EQ(std::string(e.what()), "unknown camera 'test_ball': no loaded plugin declares it");
}

TEST_F(Registry, ExceptionInTheConstructorBecomesAnErrorAtTheCall) {
  const KernelError e = kernel_error([&] { registry.create_primitive(call("test_throw", {})); });
  EXPECT_EQ(std::string(e.what()), "test_throw: test_throw refuses to be built");
  EXPECT_EQ(to_string(e.where()), "scene.pov:2:1");
}

TEST_F(Registry, ParameterErrorFromThePluginPointsAtTheValue) {
  const KernelError e =
      kernel_error([&] { registry.create_primitive(call("test_reject", {given("radius", -1.0, 4, 9)})); });
  EXPECT_EQ(std::string(e.what()), "test_reject: radius must be positive, not -1");
  EXPECT_EQ(to_string(e.where()), "scene.pov:4:9");
  // A good value builds.
  EXPECT_NE(registry.create_primitive(call("test_reject", {given("radius", 2.0, 4, 9)})), nullptr);
}

TEST_F(Registry, LoaderReportsAGivenParameterThePluginNeverRead) {
  LoadedLibrary ignore(kGood / "test_ignore.so");
  const int created_before = ignore.call_int("test_ignore_created_objects");
  const KernelError e = kernel_error([&] {
    registry.create_primitive(
        call("test_ignore", {given("size", 2.0, 2, 14), given("note", std::string("hello"), 5, 3)}));
  });
  EXPECT_EQ(std::string(e.what()), "test_ignore: parameter 'note' was given but not used");
  EXPECT_EQ(to_string(e.where()), "scene.pov:5:3");
  // The object was built, then given back to the plugin.
  EXPECT_EQ(ignore.call_int("test_ignore_created_objects"), created_before + 1);
  EXPECT_EQ(ignore.call_int("test_ignore_live_objects"), 0);
}

TEST_F(Registry, SeveralUnusedParametersAreAllNamed) {
  const KernelError e = kernel_error([&] {
    registry.create_primitive(call("test_ignore", {given("hint", Vec3(1), 3, 3), given("size", 2.0, 2, 14),
                                                   given("note", std::string("x"), 5, 3)}));
  });
  EXPECT_EQ(std::string(e.what()), "test_ignore: parameter 'hint' was given but not used (nor were 'note')");
  EXPECT_EQ(to_string(e.where()), "scene.pov:3:3");
}

TEST_F(Registry, DefaultsThePluginNeverReadAreNotReported) {
  LoadedLibrary ignore(kGood / "test_ignore.so");
  auto object = registry.create_primitive(call("test_ignore", {given("size", 2.0, 2, 14)}));
  ASSERT_NE(object, nullptr);
  EXPECT_EQ(object->bounds().upper, Vec3(2));
  EXPECT_EQ(ignore.call_int("test_ignore_live_objects"), 1);
}

TEST_F(Registry, CreatesCamerasAndLights) {
  auto camera = registry.create_camera(call("test_cam", {given("angle", 45.0, 3, 3)}));
  ASSERT_NE(camera, nullptr);
  Ray ray;
  ASSERT_TRUE(camera->generate_ray(CameraSample{}, ray));
  EXPECT_EQ(ray.origin, Vec3(0, 0, -5));  // the declared default
  EXPECT_EQ(ray.direction, Vec3(0, 0, 45));

  auto light = registry.create_light(
      call("test_lamp", {given("position", Vec3(1, 2, 3), 2, 14), given("color", Color5{1, 0.5, 0.25, 0, 0}, 2, 25),
                         given("shadowless", true, 2, 40)}));
  ASSERT_NE(light, nullptr);
  LightSample sample;
  ASSERT_TRUE(light->sample(Vec3(0), Vec2(0.5), sample));
  EXPECT_EQ(sample.position, Vec3(1, 2, 3));
  EXPECT_EQ(sample.radiance, Rgb(1, 0.5, 0.25));
  EXPECT_FALSE(light->casts_shadows());
}

TEST(RegistryLifetime, ObjectsKeepTheirLibraryAfterTheRegistryIsGone) {
  const fs::path file = kGood / "test_ball.so";
  PluginObject<Primitive> object;
  {
    PluginRegistry registry;
    registry.load_file(file);
    object = registry.create_primitive(call("test_ball", {given("center", Vec3(1), 2, 12)}));
  }
  ASSERT_TRUE(is_loaded(file));
  EXPECT_EQ(object->bounds().upper, Vec3(2));  // its code is still mapped
  object.reset();
  EXPECT_FALSE(is_loaded(file));  // the last object closed it
}

TEST_F(Registry, CreatesFromSeveralThreadsAtOnce) {
  LoadedLibrary ball(kGood / "test_ball.so");
  const int created_before = ball.call_int("test_ball_created_objects");
  std::atomic<int> built{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 50; ++i) {
        auto object = registry.create_primitive(call("test_ball", {given("center", Vec3(t), 2, 12)}));
        if (object && object->bounds().lower == Vec3(t - 1)) ++built;
      }
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(built.load(), 200);
  EXPECT_EQ(ball.call_int("test_ball_live_objects"), 0);
  EXPECT_EQ(ball.call_int("test_ball_created_objects"), created_before + 200);
}

}  // namespace
}  // namespace vermeer
