#include "depict/core/file.h"

#include <gtest/gtest.h>

#include "depict/core/error.h"
#include "helpers.h"

namespace depict {
namespace {
namespace fs = std::filesystem;

TEST(AtomicFile, WritesTheWholeContent) {
    test::TempDir dir;
    std::string data(100000, 'x');
    data[500] = '\0';
    write_file_atomic(dir / "a.bin", data);
    EXPECT_EQ(test::read_text(dir / "a.bin"), data);
}

TEST(AtomicFile, LeavesNoTemporaryFiles) {
    test::TempDir dir;
    write_file_atomic(dir / "a.txt", "one");
    write_file_atomic(dir / "a.txt", "two");
    int count = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) (void)e, ++count;
    EXPECT_EQ(count, 1);
    EXPECT_EQ(test::read_text(dir / "a.txt"), "two");
}

TEST(AtomicFile, RefusesToOverwriteAnInput) {
    test::TempDir dir;
    test::write_text(dir / "in.txt", "precious");
    clear_protected_inputs();
    protect_input(dir / "in.txt");
    EXPECT_THROW(write_file_atomic(dir / "in.txt", "gone"), InputError);
    // The same file through another spelling of its path.
    EXPECT_THROW(write_file_atomic(dir.path() / "." / "in.txt", "gone"), InputError);
    clear_protected_inputs();
    EXPECT_EQ(test::read_text(dir / "in.txt"), "precious");
}

TEST(AtomicFile, MissingFolderIsAnInputError) {
    test::TempDir dir;
    EXPECT_THROW(write_file_atomic(dir / "no/such/dir/a.txt", "x"), InputError);
    EXPECT_FALSE(fs::exists(dir / "no"));
}

TEST(ReadFile, MissingFileNamesThePath) {
    try {
        read_file("/no/such/file.png");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "/no/such/file.png");
        EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
    }
}

TEST(ReadFile, DirectoryIsAnInputError) {
    test::TempDir dir;
    EXPECT_THROW(read_file(dir.path()), InputError);
}

TEST(ReadFile, SizeLimit) {
    test::TempDir dir;
    test::write_text(dir / "big", std::string(1000, 'a'));
    EXPECT_THROW(read_file(dir / "big", 999), InputError);
    EXPECT_EQ(read_file(dir / "big", 1000).size(), 1000u);
}

TEST(InputError, MessageHasFileLineReason) {
    InputError e("style.json", 12, "bad value");
    EXPECT_STREQ(e.what(), "style.json:12: bad value");
    EXPECT_STREQ(InputError("x.obj", 0, "empty").what(), "x.obj: empty");
    EXPECT_STREQ(InputError("just a reason").what(), "just a reason");
}

}  // namespace
}  // namespace depict
