// The field cache: a warm start reads what a cold one wrote (same bits), other maps and other
// resolutions get other files, truncated or corrupt files are rebuilt with a warning, an
// unwritable folder is a warning, a folder that is a file is an input error.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "collision/distance_field.h"
#include "collision/field_cache.h"
#include "collision_test_util.h"
#include "core/errors.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;
using test::addBox;

octomap::OcTree wallWorld(double gapY) {
  octomap::OcTree tree(0.1);
  addBox(tree, {2.0, 0.0, 0.0}, {2.3, gapY, 2.0});
  addBox(tree, {2.0, gapY + 0.8, 0.0}, {2.3, 4.0, 2.0});
  addBox(tree, {0.0, 0.0, 0.0}, {4.0, 4.0, 0.2});
  return tree;
}

Bounds box4() {
  Bounds b;
  b.min = Eigen::Vector3d(0, 0, 0);
  b.max = Eigen::Vector3d(4, 4, 2);
  return b;
}

DistanceFieldOptions cached(const std::string& dir, bool lazy) {
  DistanceFieldOptions o;
  o.cacheDir = dir;
  o.tileVoxels = 16;
  if (lazy) o.eagerVoxels = 0;
  return o;
}

std::vector<std::string> cacheFiles(const std::string& dir) {
  std::vector<std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

void expectSameVoxels(const DistanceField& a, const DistanceField& b) {
  const auto& n = a.dimensions();
  ASSERT_EQ(n, b.dimensions());
  std::size_t differ = 0;
  for (int x = 0; x < n.x(); ++x)
    for (int y = 0; y < n.y(); ++y)
      for (int z = 0; z < n.z(); ++z) differ += a.voxelDistance(x, y, z) != b.voxelDistance(x, y, z);
  EXPECT_EQ(differ, 0u);
}

std::string freshDir(const std::string& name) {
  const std::string dir = test::scratchDir("field_cache_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(FieldCache, WarmStartReadsTheTilesTheColdStartWrote) {
  const std::string dir = freshDir("warm");
  const octomap::OcTree tree = wallWorld(1.0);
  const DistanceField reference(tree, box4(), 0.1);
  { const DistanceField cold(tree, box4(), 0.1, cached(dir, false)); }
  ASSERT_EQ(cacheFiles(dir).size(), 1u);
  testing::internal::CaptureStderr();
  const DistanceField warm(tree, box4(), 0.1, cached(dir, false));
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(warm.tilesReady(), warm.tileCount());  // all read, none computed
  expectSameVoxels(reference, warm);
}

TEST(FieldCache, LazyTilesAccumulateOverRuns) {
  const std::string dir = freshDir("accumulate");
  const octomap::OcTree tree = wallWorld(1.0);
  std::size_t first = 0;
  {
    const DistanceField a(tree, box4(), 0.1, cached(dir, true));
    a.distance(Eigen::Vector3d(0.5, 0.5, 0.5));
    first = a.tilesReady();
    ASSERT_GT(first, 0u);
  }
  {
    const DistanceField b(tree, box4(), 0.1, cached(dir, true));
    EXPECT_EQ(b.tilesReady(), first);  // read back
    b.distance(Eigen::Vector3d(3.5, 3.5, 1.5));
    EXPECT_GT(b.tilesReady(), first);
  }
  const DistanceField c(tree, box4(), 0.1, cached(dir, true));
  EXPECT_GT(c.tilesReady(), first);  // the second run's file holds both
  const DistanceField reference(tree, box4(), 0.1);
  expectSameVoxels(reference, c);
}

TEST(FieldCache, OtherMapOrResolutionOrSaturationIsAnotherFile) {
  const std::string dir = freshDir("keys");
  const octomap::OcTree a = wallWorld(1.0), b = wallWorld(2.0);
  { const DistanceField f(a, box4(), 0.1, cached(dir, false)); }
  { const DistanceField f(b, box4(), 0.1, cached(dir, false)); }
  EXPECT_EQ(cacheFiles(dir).size(), 2u);
  { const DistanceField f(a, box4(), 0.2, cached(dir, false)); }
  EXPECT_EQ(cacheFiles(dir).size(), 3u);
  DistanceFieldOptions o = cached(dir, false);
  o.maxDistance = 1.0;
  { const DistanceField f(a, box4(), 0.1, o); }
  EXPECT_EQ(cacheFiles(dir).size(), 4u);
  // Each warm field equals its own uncached build (no file was mixed up).
  const DistanceField warmB(b, box4(), 0.1, cached(dir, false));
  EXPECT_EQ(warmB.tilesReady(), warmB.tileCount());
  expectSameVoxels(DistanceField(b, box4(), 0.1), warmB);
  const DistanceField warmCoarse(a, box4(), 0.2, cached(dir, false));
  expectSameVoxels(DistanceField(a, box4(), 0.2), warmCoarse);
}

// Damages the one cache file, then a warm start must warn once and give the right field.
void expectRebuiltAfter(const std::string& name, const std::function<void(const std::string&)>& damage,
                        const std::string& why) {
  const std::string dir = freshDir(name);
  const octomap::OcTree tree = wallWorld(1.5);
  { const DistanceField f(tree, box4(), 0.1, cached(dir, false)); }
  const auto files = cacheFiles(dir);
  ASSERT_EQ(files.size(), 1u);
  damage(files[0]);
  testing::internal::CaptureStderr();
  {
    const DistanceField f(tree, box4(), 0.1, cached(dir, false));
    EXPECT_EQ(f.tilesReady(), f.tileCount());
    expectSameVoxels(DistanceField(tree, box4(), 0.1), f);
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "warning: cache " + files[0] + ": " + why + "; rebuilding\n");
  // The rebuilt file is good again.
  testing::internal::CaptureStderr();
  { const DistanceField f(tree, box4(), 0.1, cached(dir, false)); }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(FieldCache, TruncatedFileIsRebuiltWithAWarning) {
  expectRebuiltAfter(
      "truncated", [](const std::string& f) { fs::resize_file(f, fs::file_size(f) - 1024); },
      "checksum mismatch (truncated or corrupt)");
  expectRebuiltAfter(
      "tiny", [](const std::string& f) { fs::resize_file(f, 10); }, "truncated (10 bytes)");
}

TEST(FieldCache, CorruptByteIsRebuiltWithAWarning) {
  expectRebuiltAfter(
      "corrupt",
      [](const std::string& f) {
        std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
        io.seekp(static_cast<std::streamoff>(fs::file_size(f) / 2));
        io.put('\x7f');
      },
      "checksum mismatch (truncated or corrupt)");
}

// A scene read from a map file is keyed by the file's bytes (no occupancy digest): other
// bytes, other file; a warm start reads every tile and gives the same field, occupied count
// included.
TEST(FieldCache, MapFileScenesAreKeyedByTheFileBytes) {
  const std::string dir = freshDir("mapfile"), maps = test::scratchDir("field_cache_mapfile_maps");
  const std::string a = maps + "/a.bt", b = maps + "/b.bt";
  ASSERT_TRUE(wallWorld(1.5).writeBinaryConst(a));
  ASSERT_TRUE(wallWorld(2.0).writeBinaryConst(b));
  const ScenePtr sa = loadScene(a), sb = loadScene(b);
  ASSERT_NE(sa->mapDigest, 0u);
  ASSERT_NE(sa->mapDigest, sb->mapDigest);
  DistanceFieldOptions o = cached(dir, false);
  { const auto coldA = DistanceField::fromScene(*sa, o); }  // written when it goes
  ASSERT_EQ(cacheFiles(dir).size(), 1u);
  testing::internal::CaptureStderr();
  const auto warmA = DistanceField::fromScene(*sa, o);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(warmA->tilesReady(), warmA->tileCount());
  DistanceFieldOptions plain = o;
  plain.cacheDir.clear();
  const auto refA = DistanceField::fromScene(*sa, plain);
  EXPECT_EQ(warmA->occupiedVoxelCount(), refA->occupiedVoxelCount());
  expectSameVoxels(*refA, *warmA);
  { const auto coldB = DistanceField::fromScene(*sb, o); }
  EXPECT_EQ(cacheFiles(dir).size(), 2u);
  const auto warmB = DistanceField::fromScene(*sb, o);
  expectSameVoxels(*DistanceField::fromScene(*sb, plain), *warmB);
}

// A scene whose octree was replaced after loading (frozen obstacles, edits) no longer stands for
// its file: its field is keyed by its own occupancy, never read from the file's cache entry.
TEST(FieldCache, AnOctreeReplacedAfterLoadingIsNotMistakenForItsFile) {
  const std::string dir = freshDir("replaced"), maps = test::scratchDir("field_cache_replaced_maps");
  const std::string a = maps + "/a.bt";
  ASSERT_TRUE(wallWorld(1.5).writeBinaryConst(a));
  const ScenePtr loaded = loadScene(a);
  const DistanceFieldOptions o = cached(dir, false);
  { const auto cold = DistanceField::fromScene(*loaded, o); }
  Scene edited = *loaded;  // the digest comes along with the copy
  edited.octree = std::make_shared<octomap::OcTree>(*loaded->octree);
  addBox(*edited.octree, {0.5, 0.5, 0.2}, {1.0, 1.0, 1.5});
  DistanceFieldOptions plain = o;
  plain.cacheDir.clear();
  {
    const auto field = DistanceField::fromScene(edited, o);
    expectSameVoxels(*DistanceField::fromScene(edited, plain), *field);
    EXPECT_GT(field->occupiedVoxelCount(), DistanceField::fromScene(*loaded, plain)->occupiedVoxelCount());
  }
  EXPECT_EQ(cacheFiles(dir).size(), 2u);  // its own file, written when the field went
}

TEST(FieldCache, UnwritableFolderIsAWarningNotAnError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes anywhere";
  const std::string dir = freshDir("readonly");
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  const octomap::OcTree tree = wallWorld(1.0);
  testing::internal::CaptureStderr();
  {
    const DistanceField f(tree, box4(), 0.1, cached(dir, false));
    EXPECT_EQ(f.tilesReady(), f.tileCount());
  }
  const std::string err = testing::internal::GetCapturedStderr();
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_EQ(err.rfind("warning: cache " + dir, 0), 0u) << err;
  EXPECT_NE(err.find("field not cached"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);
}

TEST(FieldCache, UnwritableFolderAsRootStillWarns) {
  // A folder that cannot be created (its parent is a file) fails for everyone, root included.
  const std::string base = freshDir("parent_is_file");
  fs::create_directories(base);
  std::ofstream(base + "/plain") << "x";
  const octomap::OcTree tree = wallWorld(1.0);
  testing::internal::CaptureStderr();
  { const DistanceField f(tree, box4(), 0.1, cached(base + "/plain/sub", false)); }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.rfind("warning: cache ", 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);
}

TEST(FieldCache, FolderThatIsAFileIsAnInputError) {
  const std::string base = freshDir("is_file");
  fs::create_directories(base);
  const std::string file = base + "/plain";
  std::ofstream(file) << "x";
  try {
    resolveCacheDir(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--cache");
    EXPECT_NE(std::string(e.what()).find("is a file"), std::string::npos);
  }
  EXPECT_EQ(resolveCacheDir(base + "/new"), base + "/new");  // created on first write
  ::setenv(kFieldCacheEnvVar, file.c_str(), 1);
  EXPECT_THROW(resolveCacheDir(std::nullopt), InputError);
  ::setenv(kFieldCacheEnvVar, base.c_str(), 1);
  EXPECT_EQ(resolveCacheDir(std::nullopt), base);
  EXPECT_EQ(resolveCacheDir(std::string(base + "/x")), base + "/x");  // the option wins
  ::unsetenv(kFieldCacheEnvVar);
  EXPECT_EQ(resolveCacheDir(std::nullopt), std::nullopt);
}

}  // namespace
}  // namespace morphplan
