// The Open dialog's folder listing (app/io/folder_listing): what it shows, in what order, and
// which folder a half-typed path browses.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/io/folder_listing.h"
#include "test_util.h"

namespace fs = std::filesystem;
using namespace bfree;
using namespace bfree::test;

namespace {

std::vector<std::string> names(const FolderListing& l) {
    std::vector<std::string> out;
    for (const FolderEntry& e : l.entries) out.push_back(e.name + (e.folder ? "/" : ""));
    return out;
}

}  // namespace

TEST(FolderListing, FoldersFirstThenMeshesAndCutsByName) {
    const std::string d = temp_dir();
    for (const char* f : {"b.off", "A.OBJ", "c.glb", "notes.pdf", ".hidden.off", "a.cut", "x.selection.txt"})
        write_text(d + "/" + f, "");
    fs::create_directories(d + "/zeta");
    fs::create_directories(d + "/Alpha");
    const FolderListing l = list_folder(d);
    EXPECT_TRUE(l.error.empty()) << l.error;
    EXPECT_EQ(names(l), (std::vector<std::string>{"Alpha/", "zeta/", "a.cut", "A.OBJ", "b.off", "c.glb", "x.selection.txt"}));
    EXPECT_EQ(l.others, 2);  // notes.pdf, .hidden.off
    EXPECT_FALSE(l.truncated);
    const FolderListing few = list_folder(d, 3);  // the first 3 in order: both folders kept
    EXPECT_EQ(names(few), (std::vector<std::string>{"Alpha/", "zeta/", "a.cut"}));
    EXPECT_TRUE(few.truncated);
}

TEST(FolderListing, MissingFolderIsAnErrorNotAThrow) {
    const FolderListing l = list_folder("/nonexistent/folder");
    EXPECT_TRUE(l.entries.empty());
    EXPECT_NE(l.error.find("/nonexistent/folder: "), std::string::npos) << l.error;
}

TEST(FolderListing, TypedPathBrowsesItsFolder) {
    const std::string d = fs::canonical(temp_dir()).string();
    fs::create_directories(d + "/sub");
    EXPECT_EQ(browsed_folder(d + "/sub"), d + "/sub");
    EXPECT_EQ(browsed_folder(d + "/sub/"), d + "/sub");
    EXPECT_EQ(browsed_folder(d + "/sub/half-typed.o"), d + "/sub");
    EXPECT_EQ(browsed_folder(d + "/sub/../sub/x"), d + "/sub");
    EXPECT_EQ(browsed_folder(""), fs::current_path().string());
    EXPECT_EQ(browsed_folder("bare-name.off"), fs::current_path().string());
    EXPECT_EQ(browsed_folder("/"), "/");
}

// The typed name filters the listing and Tab completes it, case-insensitively, as far as the
// matches agree; a lone folder gets its '/'.
TEST(FolderListing, TypedNameFiltersAndCompletes) {
    FolderListing l;
    l.entries = {{"Models", true}, {"bull.off", false}, {"bunny.off", false}, {"BUNNY.cut", false}, {"pig.off", false}};
    EXPECT_EQ(completed_name(l, "pi"), "pig.off");
    EXPECT_EQ(completed_name(l, "bu"), "bu");       // bull, bunny: nothing in common after "bu"
    EXPECT_EQ(completed_name(l, "bun"), "bunny.");  // bunny.off and BUNNY.cut, typed case kept
    EXPECT_EQ(completed_name(l, "mo"), "Models/");
    EXPECT_EQ(completed_name(l, "x"), "x");
    EXPECT_TRUE(name_matches(l.entries[3], "bun"));
    EXPECT_FALSE(name_matches(l.entries[4], "pigs"));
    const std::string d = fs::canonical(temp_dir()).string();
    EXPECT_EQ(typed_name(d + "/half"), "half");
    EXPECT_EQ(typed_name(d + "/"), "");
    EXPECT_EQ(typed_name(d), "");  // a folder, typed without its '/'
}

// Numbers in names by their value, as file managers show them.
TEST(FolderListing, NumbersInNamesSortByValue) {
    const std::string d = temp_dir();
    for (const char* f : {"m10.off", "m2.off", "m02b.off", "M1.off"}) write_text(d + "/" + f, "");
    EXPECT_EQ(names(list_folder(d)), (std::vector<std::string>{"M1.off", "m2.off", "m02b.off", "m10.off"}));
}
