// Hostile model files are refused by the pre-check with one message naming the file and the
// line, field or depth: deep nesting, cycles, bad indices, header lies, content that is not what
// the extension says, and referenced files outside the model's folder.
#include "sf/scene/model_precheck.h"

#include <fstream>
#include <sstream>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "sf/base/input_file.h"
#include "sf/scene/load_model.h"
#include "test_support.h"

using namespace sf;

namespace {

std::filesystem::path writeFile(const std::string& name, const std::string& content) {
  return test::writeFile("precheck", name, content);
}

scene::LoadOptions inProcess() {
  scene::LoadOptions o;
  o.useCache = false;
  o.isolate = false;
  return o;
}

std::string errorOf(const std::filesystem::path& p) {
  auto s = scene::loadModel(p, inProcess());
  return s.ok() ? std::string("(loaded)") : s.error().message;
}

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

std::string deepGltf(int depth) {
  std::ostringstream o;
  o << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,"nodes":[)";
  for (int i = 0; i < depth; ++i) {
    if (i) o << ",";
    if (i + 1 < depth) o << R"({"children":[)" << i + 1 << "]}";
    else o << "{}";
  }
  o << "]}";
  return o.str();
}

// A one-triangle glTF whose buffer is a data: URI; `i2` is the third index.
std::string triangleGltf(int i2) {
  float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::uint16_t idx[4] = {0, 1, static_cast<std::uint16_t>(i2), 0};
  std::string raw(reinterpret_cast<const char*>(pos), sizeof pos);
  raw.append(reinterpret_cast<const char*>(idx), sizeof idx);
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (std::size_t i = 0; i < raw.size(); i += 3) {
    unsigned v = static_cast<unsigned char>(raw[i]) << 16;
    if (i + 1 < raw.size()) v |= static_cast<unsigned char>(raw[i + 1]) << 8;
    if (i + 2 < raw.size()) v |= static_cast<unsigned char>(raw[i + 2]);
    b64 += a[(v >> 18) & 63];
    b64 += a[(v >> 12) & 63];
    b64 += i + 1 < raw.size() ? a[(v >> 6) & 63] : '=';
    b64 += i + 2 < raw.size() ? a[v & 63] : '=';
  }
  return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"scene":0,"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},)"
         R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],)"
         R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],)"
         R"("buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,)" + b64 + R"("}]})";
}

}  // namespace

TEST(ModelPrecheck, DeepGltfIsRefusedNamingTheDepth) {
  auto m = errorOf(writeFile("deep.gltf", deepGltf(3000)));
  EXPECT_HAS(m, "deep.gltf");
  EXPECT_HAS(m, "nest 257 deep");
  EXPECT_HAS(m, "limit of 256");
}

TEST(ModelPrecheck, GltfCyclesAndSharedChildrenAreRefused) {
  auto cyc = errorOf(writeFile("cycle.gltf", R"({"asset":{"version":"2.0"},"nodes":[{"children":[1]},{"children":[0]}]})"));
  EXPECT_HAS(cyc, "cycle");
  auto two = errorOf(writeFile("two_parents.gltf", R"({"asset":{"version":"2.0"},"nodes":[{"children":[2]},{"children":[2]},{}]})"));
  EXPECT_HAS(two, "child of both node 0 and node 1");
}

TEST(ModelPrecheck, GltfIndexPastTheVertexCountIsRefused) {
  EXPECT_EQ(errorOf(writeFile("good_tri.gltf", triangleGltf(2))), "(loaded)");
  auto m = errorOf(writeFile("bad_index.gltf", triangleGltf(7)));
  EXPECT_HAS(m, "bad_index.gltf");
  EXPECT_HAS(m, "names vertex 7, but there are 3 vertices");
}

TEST(ModelPrecheck, DeepColladaAndAbsurdIndicesAreRefused) {
  std::string dae = "<?xml version=\"1.0\"?>\n<COLLADA><library_visual_scenes><visual_scene id=\"s\">\n";
  for (int i = 0; i < 2000; ++i) dae += "<node id=\"n" + std::to_string(i) + "\">\n";
  auto m = errorOf(writeFile("deep.dae", dae));
  EXPECT_HAS(m, "deep.dae:259:");
  EXPECT_HAS(m, "<node> elements nest 257 deep");
  auto p = errorOf(writeFile("neg.dae", "<COLLADA>\n<triangles count=\"1\">\n<p>0 1 -2147483649</p></triangles></COLLADA>"));
  EXPECT_HAS(p, "neg.dae:3:");
  EXPECT_HAS(p, "-2147483649");
  auto c = errorOf(writeFile("count.dae", "<COLLADA>\n<float_array id=\"a\" count=\"4000000000\">0</float_array></COLLADA>"));
  EXPECT_HAS(c, "count=\"4000000000\"");
}

TEST(ModelPrecheck, OffFaceIndexOutOfRangeNamesTheLine) {
  const std::string off = "OFF\n# a comment\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 17\n";
  auto m = errorOf(writeFile("bad_index.off", off));
  EXPECT_HAS(m, "bad_index.off:9: face 1 names vertex 17, but there are 4 vertices");
  auto n = errorOf(writeFile("neg_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"));
  EXPECT_HAS(n, "neg_index.off:6: face 0 names vertex -1");
  EXPECT_EQ(errorOf(writeFile("good.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")), "(loaded)");
}

TEST(ModelPrecheck, HeaderCountsBeyondTheFileAreRefused) {
  auto off = errorOf(writeFile("huge.off", "OFF\n2147483648 1 0\n0 0 0\n"));
  EXPECT_HAS(off, "declares 2147483648 vertices");
  auto ply = errorOf(writeFile("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                                             "property float x\nproperty float y\nproperty float z\nend_header\nabc"));
  EXPECT_HAS(ply, "huge.ply:3:");
  EXPECT_HAS(ply, "4000000000 vertex elements");
  auto big = errorOf(writeFile("too_big.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n"));
  EXPECT_HAS(big, "below 2^32");
  auto noEnd = errorOf(writeFile("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n" + std::string(70000, ' ')));
  EXPECT_HAS(noEnd, "end_header");
  std::string stl(84, '\0');
  stl[80] = '\x10';  // 16 triangles declared, none present
  EXPECT_HAS(errorOf(writeFile("short.stl", stl)), "declaring 16 triangles");
}

TEST(ModelPrecheck, PlyFaceIndicesAreChecked) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(errorOf(writeFile("good.ply", head + "3 0 1 2\n")), "(loaded)");
  EXPECT_HAS(errorOf(writeFile("bad_index.ply", head + "3 0 1 9\n")), "bad_index.ply:13: face 0 names vertex 9, but there are 3 vertices");
  std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.append(reinterpret_cast<const char*>(v), sizeof v);
  bin.push_back('\3');
  std::int32_t f[3] = {0, -5, 2};
  bin.append(reinterpret_cast<const char*>(f), sizeof f);
  EXPECT_HAS(errorOf(writeFile("bad_binary.ply", bin)), "face 0 names vertex -5");
}

TEST(ModelPrecheck, ContentThatIsNotWhatTheExtensionSaysIsRefused) {
  auto m = errorOf(writeFile("x.gltf", "ply\nformat ascii 1.0\nend_header\n"));
  EXPECT_HAS(m, "x.gltf: the content is a PLY file, not glTF (rename it .ply)");
  EXPECT_HAS(errorOf(writeFile("y.ply", "{\"asset\":{}}")), "not PLY (rename it .gltf)");
  EXPECT_HAS(errorOf(writeFile("z.obj", "ply\nformat ascii 1.0\nend_header\n")), "the content is a PLY file");
  EXPECT_HAS(errorOf(writeFile("w.dae", "hello")), "not an XML (COLLADA) file");
}

TEST(ModelPrecheck, ReferencedFilesStayInsideTheModelsFolder) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n";
  writeFile("escape.mtl", "newmtl m\nKd 1 0 0\nmap_Kd /etc/passwd\n");
  EXPECT_HAS(errorOf(writeFile("escape.obj", "mtllib escape.mtl\n" + tri)), "texture \"/etc/passwd\": an absolute path");
  // An existing file one folder up (a missing one would be tolerated as a missing texture).
  std::ofstream(test::outputDir() / "outside.png") << "x";
  writeFile("up.mtl", "newmtl m\nKd 1 0 0\nmap_Kd ../outside.png\n");
  EXPECT_HAS(errorOf(writeFile("up.obj", "mtllib up.mtl\n" + tri)), "outside the model's folder");
  EXPECT_HAS(errorOf(writeFile("stdin.obj", "mtllib /dev/stdin\n" + tri)), "mtllib \"/dev/stdin\"");
  // A missing texture stays tolerated.
  writeFile("missing.mtl", "newmtl m\nKd 1 0 0\nmap_Kd not_here.png\n");
  EXPECT_EQ(errorOf(writeFile("missing.obj", "mtllib missing.mtl\n" + tri)), "(loaded)");
  // --allow-external-files lets an absolute path through (and /etc/passwd is then simply not an image).
  InputLimits l = inputLimits();
  InputLimits ext = l;
  ext.allowExternalFiles = true;
  setInputLimits(ext);
  EXPECT_EQ(errorOf(test::outputDir() / "precheck" / "escape.obj"), "(loaded)");
  setInputLimits(l);
}

TEST(ModelPrecheck, FifoTextureIsRefusedQuickly) {
  auto dir = test::outputDir() / "precheck";
  std::filesystem::create_directories(dir);
  auto fifo = dir / "fifo.png";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  writeFile("fifo.mtl", "newmtl m\nKd 1 0 0\nmap_Kd fifo.png\n");
  auto m = errorOf(writeFile("fifo.obj", "mtllib fifo.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n"));
  EXPECT_HAS(m, "FIFO");
}
