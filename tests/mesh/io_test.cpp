#include "depict/mesh/io.h"

#include <gtest/gtest.h>

#include "depict/core/error.h"
#include "helpers.h"

namespace depict::mesh {
namespace {

const char* kTetrahedronObj =
    "# a tetrahedron\n"
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST(MeshIo, LoadsObjThroughAssimp) {
    test::TempDir dir;
    test::write_text(dir / "tet.obj", kTetrahedronObj);
    TriangleMesh m = load_mesh((dir / "tet.obj").string());
    EXPECT_EQ(m.vertex_count(), 4u);
    EXPECT_EQ(m.triangle_count(), 4u);
    EXPECT_EQ(m.normals.size(), 4u);
}

TEST(MeshIo, PositionsCellsFormat) {
    TriangleMesh m = parse_positions_cells(
        "exports.positions=[[0,0,0],[1,0,0],[0,1,0],[0,0,1]];\n"
        "exports.cells=[[0,2,1],[0,1,3],[0,3,2],[1,2,3]];\n",
        "tet.js");
    EXPECT_EQ(m.triangle_count(), 4u);
    TriangleMesh j = parse_positions_cells(
        R"({"positions": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "cells": [[0,1,2,3]]})", "quad.json");
    EXPECT_EQ(j.triangle_count(), 2u);  // the quad is fanned into two triangles
    EXPECT_THROW(parse_positions_cells("exports.positions=[[0,0]];exports.cells=[]", "x.js"),
                 InputError);
    EXPECT_THROW(
        parse_positions_cells("exports.positions=[[0,0,0]];exports.cells=[[0,1,5]]", "x.js"),
        InputError);
    EXPECT_THROW(parse_positions_cells("exports.positions=[[0,0,0],", "x.js"), InputError);
    // Found by fuzz/fuzz_positions_cells: number overflow inside an array.
    EXPECT_THROW(
        parse_positions_cells("exports.positions=[[1e99999,0,0]];exports.cells=[[0,0,0]]", "x.js"),
        InputError);
}

TEST(MeshIo, BadInputsAreInputErrors) {
    test::TempDir dir;
    test::write_text(dir / "notes.txt", "This is a shopping list, not a mesh.\nmilk\neggs\n");
    test::write_text(dir / "empty.obj", "");
    test::write_text(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    test::write_text(dir / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    test::write_text(dir / "flat.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n");
    for (const char* name :
         {"notes.txt", "empty.obj", "points.obj", "nan.obj", "flat.obj", "missing.obj"}) {
        try {
            load_mesh((dir / name).string());
            ADD_FAILURE() << name << " loaded";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace depict::mesh
