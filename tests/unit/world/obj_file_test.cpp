// The one OBJ reader: triangulation, and errors that name the file (and the
// line where tinyobjloader reports one).

#include <gtest/gtest.h>

#include <fstream>

#include "starling/common/errors.hpp"
#include "starling/world/obj_file.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

std::filesystem::path write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

std::string error_of(const std::filesystem::path& file) {
  try {
    read_obj_file(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ObjFile, QuadsAreTriangulatedAndDegenerateTrianglesDropped) {
  const auto file = write(test::scratch_dir("obj") / "quad.obj",
                          "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 1 2 3 4\nf 1 2 5\n");
  const ObjTriangles o = read_obj_file(file);
  EXPECT_EQ(o.vertices.size(), 5u);
  EXPECT_EQ(o.triangles.size(), 2u);  // the quad's two; (1, 2, 5) is collinear
}

TEST(ObjFile, ErrorsNameTheFile) {
  const auto dir = test::scratch_dir("obj");
  const std::string missing = error_of(dir / "missing.obj");
  EXPECT_NE(missing.find((dir / "missing.obj").string() + ": OBJ file not found"), std::string::npos) << missing;

  const auto index = write(dir / "index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  const std::string bad_index = error_of(index);
  EXPECT_NE(bad_index.find(index.string() + ": malformed OBJ"), std::string::npos) << bad_index;
  EXPECT_NE(bad_index.find("refers to vertex 9 but the file has 3 vertices"), std::string::npos) << bad_index;

  const auto syntax = write(dir / "syntax.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 x\n");
  const std::string bad_face = error_of(syntax);
  EXPECT_NE(bad_face.find(syntax.string() + ": malformed OBJ"), std::string::npos) << bad_face;
  EXPECT_NE(bad_face.find("line 5"), std::string::npos) << bad_face;  // tinyobjloader's line

  const auto empty = write(dir / "empty.obj", "# vertices only\nv 0 0 0\nv 1 0 0\n");
  const std::string no_faces = error_of(empty);
  EXPECT_NE(no_faces.find(empty.string() + ": malformed OBJ: no faces"), std::string::npos) << no_faces;

  const auto flat = write(dir / "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_NE(error_of(flat).find("no faces with an area"), std::string::npos);
}

}  // namespace
}  // namespace starling
