// Loading scenes and maps: the real map, the demo scene, primitives, and every kind of bad input.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <random>

#include "core/errors.h"
#include "scene_test_util.h"

namespace morphplan {
namespace {

namespace fs = std::filesystem;

const std::string kGeb = test::geb079Path();

// Expects an InputError whose message names the file and contains `fragment`.
void expectInputError(const std::string& path, const std::string& fragment) {
  try {
    loadScene(path);
    ADD_FAILURE() << path << ": loaded, expected an InputError containing '" << fragment << "'";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "message must be one line: " << msg;
  }
}

std::string writeScene(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  test::writeBytes(path, text);
  return path;
}

const char* kGood = R"(name: tiny
map:
  resolution: 0.1
  primitives:
    - {type: box, centre: [2, 1, 1], size: [0.4, 0.4, 2]}
    - {type: cylinder, centre: [3, 1, 1], radius: 0.3, height: 2}
    - type: wall
      centre: [4, 1, 1]
      size: [0.2, 2, 2]
      gaps:
        - {shape: rectangle, centre: [4, 0.5, 1], width: 0.4, height: 0.6}
        - {shape: cross, centre: [4, 1.5, 1], width: 0.6, height: 0.8, arm_width: 0.2, arm_height: 0.2, arm_offset: 0.1}
bounds: {min: [0, 0, 0], max: [5, 2, 2]}
start: {position: [0.5, 1, 1], radius: 0.2}
goal: {position: [4.5, 1, 1]}
payload: {shape: box, size: [0.2, 0.2, 0.4], mass_kg: 0.16, offset: [0, 0, -0.1]}
grasp_radius_m: 0.15
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(SceneLoad, Geb079HasTheLeafCountOctoMapReports) {
  const ScenePtr s = loadScene(kGeb);
  EXPECT_EQ(s->occupiedLeafCount(), 143729u);
  EXPECT_DOUBLE_EQ(s->resolution, 0.08);
  EXPECT_FALSE(s->start.has_value());
  double x0, y0, z0, x1, y1, z1;
  s->octree->getMetricMin(x0, y0, z0);
  s->octree->getMetricMax(x1, y1, z1);
  EXPECT_EQ(s->bounds.min, Eigen::Vector3d(x0, y0, z0));
  EXPECT_EQ(s->bounds.max, Eigen::Vector3d(x1, y1, z1));
  // Same count as OctoMap's own reader.
  octomap::OcTree ref(0.1);
  ASSERT_TRUE(ref.readBinary(kGeb));
  std::size_t n = 0;
  for (auto it = ref.begin_leafs(); it != ref.end_leafs(); ++it) n += ref.isNodeOccupied(*it);
  EXPECT_EQ(n, s->occupiedLeafCount());
  EXPECT_EQ(ref.size(), s->octree->size());
}

TEST(SceneLoad, Geb079DemoStartAndGoalAreClearAndConnected) {
  const ScenePtr s = loadScene(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/scenes/geb079_demo.yaml");
  ASSERT_TRUE(s->start && s->goal);
  EXPECT_EQ(s->occupiedLeafCount(), 143729u);
  const auto& tree = *s->octree;
  // >= 0.4 m from every occupied voxel (box distance), and the surrounding 0.4 m ball is mapped.
  for (const auto& e : {*s->start, *s->goal}) {
    const Eigen::Vector3d p = e.position;
    double nearest = 1e9;
    const octomap::point3d lo(p.x() - 1, p.y() - 1, p.z() - 1), hi(p.x() + 1, p.y() + 1, p.z() + 1);
    for (auto it = tree.begin_leafs_bbx(lo, hi); it != tree.end_leafs_bbx(); ++it) {
      if (!tree.isNodeOccupied(*it)) continue;
      const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
      nearest =
          std::min(nearest, ((p - c).cwiseAbs().array() - 0.5 * it.getSize()).cwiseMax(0.0).matrix().norm());
    }
    EXPECT_GE(nearest, 0.4) << p.transpose();
    EXPECT_NE(tree.search(p.x(), p.y(), p.z()), nullptr) << "endpoint in unmapped space";
  }
  // Different rooms: on either side of the central corridor (y in about [-1.3, 1.2]).
  EXPECT_GT(s->start->position.y(), 1.5);
  EXPECT_LT(s->goal->position.y(), -1.5);
  // Connected through doors: BFS over mapped-free voxels 0.2 m clear of occupied ones.
  const auto grid = test::voxelGrid(tree, s->bounds);
  std::vector<char> free(grid.occ.size(), 0);
  for (int k = 0; k < grid.n.z(); ++k)
    for (int j = 0; j < grid.n.y(); ++j)
      for (int i = 0; i < grid.n.x(); ++i) {
        const Eigen::Vector3d c = grid.centre(i, j, k);
        const auto* node = tree.search(c.x(), c.y(), c.z());
        free[grid.index(i, j, k)] = node && !tree.isNodeOccupied(node);
      }
  const int m = 3;  // 0.2 m inflation at 0.08 m: cells within 2.5 voxels
  std::vector<char> clear = free;
  for (int k = 0; k < grid.n.z(); ++k)
    for (int j = 0; j < grid.n.y(); ++j)
      for (int i = 0; i < grid.n.x(); ++i) {
        if (!grid.occ[grid.index(i, j, k)]) continue;
        for (int c = -m; c <= m; ++c)
          for (int b = -m; b <= m; ++b)
            for (int a = -m; a <= m; ++a)
              if ((a * a + b * b + c * c) * grid.res * grid.res <= 0.2 * 0.2 &&
                  grid.inside(i + a, j + b, k + c))
                clear[grid.index(i + a, j + b, k + c)] = 0;
      }
  EXPECT_TRUE(test::reachable(grid, clear, grid.cellOf(s->start->position), grid.cellOf(s->goal->position)));
}

TEST(SceneLoad, EveryShippedSceneLoads) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(std::string(MORPHPLAN_SOURCE_DIR) + "/configs/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    ++n;
    const ScenePtr s = loadScene(entry.path().string());
    EXPECT_GT(s->occupiedLeafCount(), 0u) << entry.path();
    EXPECT_TRUE(s->start && s->goal) << entry.path();
  }
  EXPECT_GE(n, 2);
}

TEST(SceneLoad, PrimitivesSceneParsesEveryField) {
  const std::string dir = test::scratchDir("load_good");
  const ScenePtr s = loadScene(writeScene(dir, "tiny.yaml", kGood));
  EXPECT_EQ(s->name, "tiny");
  ASSERT_EQ(s->primitives.size(), 3u);
  EXPECT_EQ(s->primitives[2].gaps.size(), 2u);
  EXPECT_EQ(s->primitives[2].gaps[1].shape, Primitive::Gap::Shape::Cross);
  EXPECT_DOUBLE_EQ(s->primitives[2].gaps[1].armOffset, 0.1);
  ASSERT_TRUE(s->start && s->goal && s->payload && s->graspRadius);
  EXPECT_DOUBLE_EQ(*s->start->radius, 0.2);
  EXPECT_FALSE(s->goal->radius.has_value());
  EXPECT_DOUBLE_EQ(s->payload->mass, 0.16);
  EXPECT_DOUBLE_EQ(*s->graspRadius, 0.15);
  EXPECT_EQ(s->bounds.max, Eigen::Vector3d(5, 2, 2));
  EXPECT_TRUE(s->mapPath.empty());
  // Rasterised: occupied exactly where a voxel centre lies inside a primitive.
  const auto keys = test::occupiedKeys(*s->octree);
  std::size_t expected = 0;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) {
        const Eigen::Vector3d c((i + 0.5) * 0.1, (j + 0.5) * 0.1, (k + 0.5) * 0.1);
        bool inside = false;
        for (const auto& p : s->primitives) inside = inside || primitiveContains(p, c);
        expected += inside;
        EXPECT_EQ(test::occupiedAt(*s->octree, c), inside) << c.transpose();
      }
  EXPECT_EQ(keys.size(), expected);
  EXPECT_EQ(s->occupiedLeafCount(), expected);
}

TEST(SceneLoad, RawOtFileLoadsLikeTheBt) {
  const std::string dir = test::scratchDir("load_ot");
  const ScenePtr bt = loadScene(kGeb);
  ASSERT_TRUE(bt->octree->write(dir + "/geb.ot"));
  const ScenePtr ot = loadScene(dir + "/geb.ot");
  EXPECT_EQ(ot->occupiedLeafCount(), 143729u);
  EXPECT_EQ(test::occupiedKeys(*ot->octree), test::occupiedKeys(*bt->octree));
}

TEST(SceneLoad, MissingAndUnreadableFiles) {
  const std::string dir = test::scratchDir("load_missing");
  expectInputError(dir + "/nope.yaml", "not found");
  expectInputError(dir + "/nope.bt", "not found");
  expectInputError(dir, "directory");
  expectInputError(
      writeScene(dir, "ref.yaml",
                 replaced(kGood, "  resolution: 0.1\n  primitives:", "  file: gone.bt\n  primitives:")),
      "gone.bt");
  test::writeBytes(dir + "/empty.bt", "");
  expectInputError(dir + "/empty.bt", "empty");
  expectInputError(writeScene(dir, "empty.yaml", ""), "empty");
}

TEST(SceneLoad, MalformedYamlUnknownKeysAndWrongTypes) {
  const std::string dir = test::scratchDir("load_bad_yaml");
  expectInputError(writeScene(dir, "syntax.yaml", "name: [unclosed\nmap: {"), "malformed YAML");
  expectInputError(writeScene(dir, "list.yaml", "- a\n- b\n"), "mapping");
  expectInputError(writeScene(dir, "topkey.yaml", std::string(kGood) + "colour: red\n"), "colour");
  expectInputError(
      writeScene(dir, "startkey.yaml", replaced(kGood, "radius: 0.2}", "radius: 0.2, speed: 1}")),
      "start: unknown key(s): speed");
  expectInputError(writeScene(dir, "primkey.yaml",
                              replaced(kGood, "size: [0.4, 0.4, 2]}", "size: [0.4, 0.4, 2], rot: 1}")),
                   "primitives[0]: unknown key(s): rot");
  expectInputError(writeScene(dir, "type.yaml", replaced(kGood, "type: box", "type: cone")), "cone");
  expectInputError(
      writeScene(dir, "vec.yaml", replaced(kGood, "position: [0.5, 1, 1]", "position: [0.5, 1]")),
      "start.position");
  expectInputError(writeScene(dir, "str.yaml", replaced(kGood, "radius: 0.3", "radius: wide")),
                   "primitives[1].radius");
  expectInputError(writeScene(dir, "res.yaml", replaced(kGood, "resolution: 0.1", "resolution: [1]")),
                   "map.resolution");
  expectInputError(writeScene(dir, "name.yaml", replaced(kGood, "name: tiny", "name: [a]")), "name");
  expectInputError(writeScene(dir, "nomap.yaml", "name: x\nbounds: {min: [0,0,0], max: [1,1,1]}\n"), "map");
  expectInputError(writeScene(dir, "nothing.yaml", "name: x\nmap: {resolution: 0.1}\n"), "map");
  expectInputError(
      writeScene(dir, "gapkey.yaml",
                 replaced(kGood, "width: 0.4, height: 0.6}", "width: 0.4, height: 0.6, depth: 1}")),
      "gaps[0]: unknown key(s): depth");
  expectInputError(
      writeScene(dir, "payload.yaml", replaced(kGood, "shape: box, size", "shape: sphere, size")),
      "payload.shape");
  expectInputError(writeScene(dir, "binary.yaml", std::string("name: x\0\x01\x02", 10)), "not a text file");
}

TEST(SceneLoad, NonFiniteAndNegativeNumbers) {
  const std::string dir = test::scratchDir("load_bad_numbers");
  expectInputError(
      writeScene(dir, "nan.yaml", replaced(kGood, "position: [0.5, 1, 1]", "position: [.nan, 1, 1]")),
      "start.position");
  expectInputError(writeScene(dir, "inf.yaml", replaced(kGood, "radius: 0.3", "radius: .inf")),
                   "primitives[1].radius");
  expectInputError(
      writeScene(dir, "negsize.yaml", replaced(kGood, "size: [0.4, 0.4, 2]", "size: [0.4, -0.4, 2]")),
      "primitives[0].size");
  expectInputError(writeScene(dir, "negrad.yaml", replaced(kGood, "radius: 0.2}", "radius: -0.2}")),
                   "start.radius");
  expectInputError(writeScene(dir, "zerores.yaml", replaced(kGood, "resolution: 0.1", "resolution: 0")),
                   "map.resolution");
  expectInputError(writeScene(dir, "negmass.yaml", replaced(kGood, "mass_kg: 0.16", "mass_kg: -1")),
                   "payload.mass_kg");
  expectInputError(
      writeScene(dir, "grasp.yaml", replaced(kGood, "grasp_radius_m: 0.15", "grasp_radius_m: .nan")),
      "grasp_radius_m");
  expectInputError(
      writeScene(dir, "gapw.yaml", replaced(kGood, "width: 0.4, height: 0.6", "width: -0.4, height: 0.6")),
      "gaps[0].width");
  expectInputError(writeScene(dir, "bounds.yaml", replaced(kGood, "max: [5, 2, 2]", "max: [5, -2, 2]")),
                   "bounds");
  expectInputError(writeScene(dir, "fine.yaml", replaced(kGood, "resolution: 0.1", "resolution: 0.0001")),
                   "resolution");
}

TEST(SceneLoad, EndpointsOutsideTheBounds) {
  const std::string dir = test::scratchDir("load_outside");
  expectInputError(
      writeScene(dir, "start.yaml", replaced(kGood, "position: [0.5, 1, 1]", "position: [-0.5, 1, 1]")),
      "start.position");
  expectInputError(
      writeScene(dir, "goal.yaml", replaced(kGood, "position: [4.5, 1, 1]", "position: [4.5, 1, 9]")),
      "goal.position");
}

TEST(SceneLoad, EmptyMaps) {
  const std::string dir = test::scratchDir("load_empty_map");
  // Primitives that miss the bounds entirely.
  expectInputError(writeScene(dir, "outside.yaml",
                              "map:\n  primitives: [{type: box, centre: [50, 50, 50], size: [1, 1, 1]}]\n"
                              "bounds: {min: [0, 0, 0], max: [5, 2, 2]}\n"),
                   "no occupied voxels");
  // A valid .bt with only free space.
  octomap::OcTree tree(0.1);
  tree.updateNode(octomap::point3d(0.05f, 0.05f, 0.05f), false);
  ASSERT_TRUE(tree.writeBinary(dir + "/free.bt"));
  expectInputError(dir + "/free.bt", "no occupied voxels");
  // And a scene pointing to it.
  expectInputError(writeScene(dir, "free.yaml", "map: {file: free.bt}\n"), "no occupied voxels");
}

TEST(SceneLoad, CorruptOctreesAreInputErrorsNotCrashes) {
  const std::string dir = test::scratchDir("load_corrupt");
  const std::string good = test::readBytes(kGeb);
  ASSERT_GT(good.size(), 100000u);
  const std::size_t dataStart = good.find("data\n") + 5;
  // Truncated at several places (header, data start, middle, one byte short).
  for (std::size_t cut :
       {std::size_t{10}, dataStart - 3, dataStart, dataStart + 1, good.size() / 2, good.size() - 1}) {
    const std::string path = dir + "/cut_" + std::to_string(cut) + ".bt";
    test::writeBytes(path, good.substr(0, cut));
    expectInputError(path, "");
  }
  // Random bytes behind a valid header, and random bytes throughout.
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 8; ++trial) {
    std::string noise(4096 + 977 * trial, '\0');
    for (auto& c : noise) c = static_cast<char>(rng() & 0xff);
    const std::string a = dir + "/noise_body_" + std::to_string(trial) + ".bt";
    test::writeBytes(a, good.substr(0, dataStart) + noise);
    expectInputError(a, "corrupt");
    const std::string b = dir + "/noise_all_" + std::to_string(trial) + ".bt";
    test::writeBytes(b, noise);
    expectInputError(b, "");
    const std::string c = dir + "/noise_all_" + std::to_string(trial) + ".ot";
    test::writeBytes(c, noise);
    expectInputError(c, "");
  }
  // All-ones data: every child claims children (OctoMap alone would recurse without end).
  test::writeBytes(dir + "/deep.bt", good.substr(0, dataStart) + std::string(100000, '\xff'));
  expectInputError(dir + "/deep.bt", "corrupt");
  // Header lies about the node count.
  std::string wrongSize = good;
  const auto sizePos = wrongSize.find("size ");
  wrongSize.replace(sizePos, 5, "size 1");
  test::writeBytes(dir + "/size.bt", wrongSize);
  expectInputError(dir + "/size.bt", "corrupt");
  // Bad resolution, wrong tree type, a .bt that is a YAML file.
  test::writeBytes(dir + "/res.bt", replaced(good.substr(0, dataStart + 64), "res 0.08", "res nan"));
  expectInputError(dir + "/res.bt", "resolution");
  test::writeBytes(dir + "/type.bt", replaced(good, "id OcTree", "id ColorOcTree"));
  expectInputError(dir + "/type.bt", "ColorOcTree");
  test::writeBytes(dir + "/text.bt", kGood);
  expectInputError(dir + "/text.bt", "not an OctoMap file");
  // A truncated .ot.
  const ScenePtr bt = loadScene(kGeb);
  ASSERT_TRUE(bt->octree->write(dir + "/geb.ot"));
  const std::string ot = test::readBytes(dir + "/geb.ot");
  test::writeBytes(dir + "/cut.ot", ot.substr(0, ot.size() / 3));
  expectInputError(dir + "/cut.ot", "truncated");
  // A scene YAML naming a corrupt map names the map file.
  test::writeBytes(dir + "/scene.yaml", "map: {file: deep.bt}\n");
  expectInputError(dir + "/scene.yaml", "deep.bt");
}

TEST(SceneLoad, SaveWritesYamlAndBtAndIsByteStable) {
  const std::string dir = test::scratchDir("save_stable");
  const ScenePtr s = loadScene(writeScene(dir, "tiny.yaml", kGood));
  saveScene(*s, dir + "/out1.yaml");
  const std::string y1 = test::readBytes(dir + "/out1.yaml"), b1 = test::readBytes(dir + "/tiny.bt");
  EXPECT_NE(y1.find("file: tiny.bt"), std::string::npos);
  EXPECT_NE(y1.find("primitives:"), std::string::npos);
  const ScenePtr back = loadScene(dir + "/out1.yaml");
  EXPECT_EQ(test::occupiedKeys(*back->octree), test::occupiedKeys(*s->octree));
  EXPECT_EQ(back->mapPath, (fs::path(dir) / "tiny.bt").lexically_normal().string());
  saveScene(*back, dir + "/out2.yaml");
  EXPECT_EQ(test::readBytes(dir + "/out2.yaml"), y1);
  EXPECT_EQ(test::readBytes(dir + "/tiny.bt"), b1);
  Scene bad = *s;
  bad.name = "../escape";
  EXPECT_THROW(saveScene(bad, dir + "/x.yaml"), InputError);
  EXPECT_THROW(saveScene(*s, dir + "/no/such/dir/x.yaml"), InputError);
}

}  // namespace
}  // namespace morphplan
