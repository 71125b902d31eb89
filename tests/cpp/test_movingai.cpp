// The MovingAI reader: the maps and queries under data/movingai, and every kind of broken file, each
// named by its path and line.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "canonical_world.hpp"
#include "gridnav/movingai.hpp"

using namespace gridnav;

namespace {

// A file with the given text in a fresh directory under the system's temporary directory, named
// after the process so that test binaries running at the same time do not share it.
class TempFile {
public:
    TempFile(const std::string& name, const std::string& text)
        : dir_(std::filesystem::temp_directory_path() /
               ("gridnav_test_movingai_" + std::to_string(getpid()) + "_" + std::to_string(++counter_))) {
        std::filesystem::create_directories(dir_);
        std::ofstream(path(name), std::ios::binary) << text;
        name_ = name;
    }
    ~TempFile() {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    std::string path() const { return path(name_); }
    std::string dir() const { return dir_.string(); }

private:
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    static inline int counter_ = 0;
    std::filesystem::path dir_;
    std::string name_;
};

// The message of the std::invalid_argument that reading `text` as a map (or scenario) throws.
template <class Read>
std::string error_of(const std::string& text, Read read, const char* name = "broken.map") {
    const TempFile f(name, text);
    try {
        read(f.path());
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        CHECK(message.rfind(f.path() + ":", 0) == 0);  // the file comes first
        return message.substr(f.path().size());
    }
    FAIL("no std::invalid_argument for: " << text);
    return {};
}

std::string map_error(const std::string& text) { return error_of(text, read_movingai_map); }

std::string scen_error(const std::string& text) { return error_of(text, read_movingai_scenario, "broken.scen"); }

const std::string kHeader = "type octile\nheight 2\nwidth 3\nmap\n";
const std::string kQuery = "0\tm.map\t3\t2\t0\t0\t2\t1\t2.41421356\n";

}  // namespace

TEST_CASE("the MovingAI maps: sizes, frame and cells") {
    const OccupancyGrid arena = read_movingai_map(test::movingai_file("arena.map"));
    const GridGeometry& g = arena.geometry();
    CHECK(g.width() == 49);
    CHECK(g.height() == 49);
    CHECK(g.resolution() == 1.0);
    CHECK(g.origin_x() == -0.5);
    CHECK(g.origin_y() == -0.5);
    // Row 0 is all 'T' (trees: blocked); row 1 starts "TTT.".
    for (int x = 0; x < 49; ++x) REQUIRE(arena.occupied(Cell{x, 0}));
    CHECK(arena.occupied(Cell{2, 1}));
    CHECK_FALSE(arena.occupied(Cell{3, 1}));
    CHECK(arena.is_free_point(3.0, 1.0));  // the centre of map cell (3, 1) is the point (3, 1)

    // Not square: 65 columns, 81 rows.
    const OccupancyGrid den = read_movingai_map(test::movingai_file("den312d.map"));
    CHECK(den.geometry().width() == 65);
    CHECK(den.geometry().height() == 81);
    // "\r\n" line ends.
    const OccupancyGrid berlin = read_movingai_map(test::movingai_file("Berlin_0_256.map"));
    CHECK(berlin.geometry().width() == 256);
    CHECK(berlin.geometry().height() == 256);

    // '.', 'G' and 'S' are free; anything else blocked.
    const TempFile f("tiny.map", kHeader + ".GS\n@TW\n");
    const OccupancyGrid tiny = read_movingai_map(f.path());
    CHECK(tiny.occupied_count() == 3);
    for (int x = 0; x < 3; ++x) {
        CHECK_FALSE(tiny.occupied(Cell{x, 0}));
        CHECK(tiny.occupied(Cell{x, 1}));
    }
}

TEST_CASE("the MovingAI scenarios: every query, in order, on free cells of its map") {
    const std::vector<MovingAIQuery> arena = read_movingai_scenario(test::movingai_file("arena.map.scen"));
    REQUIRE(arena.size() == 2);
    CHECK(arena[0].bucket == 15);
    CHECK(arena[0].map == "maps/dao/arena.map");
    CHECK(arena[0].map_width == 49);
    CHECK(arena[0].map_height == 49);
    CHECK(arena[0].start == Vector2(1, 7));
    CHECK(arena[0].goal == Vector2(47, 44));
    CHECK(arena[0].octile_length == 61.3259);
    CHECK(arena[1].goal == Vector2(47, 46));
    const OccupancyGrid map = read_movingai_map(test::movingai_file("arena.map"));
    for (const char* scen : {"arena.map.scen", "den312d.map.scen", "Berlin_0_256.map.scen", "room-32-32-4-even-1.scen"}) {
        CAPTURE(scen);
        CHECK(read_movingai_scenario(test::movingai_file(scen)).size() == 2);
    }
    for (const MovingAIQuery& q : arena) {
        CHECK(map.is_free_point(q.start.x(), q.start.y()));
        CHECK(map.is_free_point(q.goal.x(), q.goal.y()));
    }
}

TEST_CASE("a MovingAI file that cannot be opened is a FileOpenError naming the path") {
    const std::string missing = (std::filesystem::temp_directory_path() / "gridnav_no_such_dir" / "none.map").string();
    try {
        read_movingai_map(missing);
        FAIL("no FileOpenError");
    } catch (const FileOpenError& e) {
        CHECK(e.path() == missing);
        CHECK(e.error_code() == ENOENT);
        CHECK(std::string(e.what()).find(missing) != std::string::npos);
    }
    CHECK_THROWS_AS(read_movingai_scenario(missing), FileOpenError);
    const TempFile f("x.map", "");
    try {
        read_movingai_map(f.dir());
        FAIL("no FileOpenError");
    } catch (const FileOpenError& e) {
        CHECK(e.error_code() == EISDIR);
    }
}

TEST_CASE("a malformed MovingAI map names the line and what was expected") {
    CHECK(map_error("") == ":1: expected 'type octile', 'height H', 'width W' or 'map', got the end of the file");
    CHECK(map_error("...\n") == ":1: expected 'type octile', 'height H', 'width W' or 'map', got '...'");
    CHECK(map_error("type octile\nheight 2\nmap\n...\n") ==
          ":3: expected 'type octile', 'height H' and 'width W' before 'map', got no 'width W'");
    CHECK(map_error("type grid\n") == ":1: expected 'type octile', got 'type grid'");
    CHECK(map_error("type octile\nheight two\n") == ":2: expected a whole number >= 1 after 'height', got 'two'");
    CHECK(map_error("type octile\nwidth 0\n") == ":2: expected a whole number >= 1 after 'width', got '0'");
    CHECK(map_error("type octile\nwidth 3\nwidth 3\n") == ":3: expected one 'width' line, got a second one");
    CHECK(map_error(kHeader + "...\n..\n") == ":6: expected a map row of 3 cells, got 2 cells");
    CHECK(map_error(kHeader + "...\n") == ":6: expected 2 map rows, got the end of the file");
    CHECK(map_error(kHeader + "...\n...\n...\n") == ":7: expected nothing after the 2 map rows, got '...'");
    // Blank lines after the rows and "\r\n" line ends are fine.
    const TempFile ok("ok.map", "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n...\r\n.@.\r\n\r\n");
    CHECK(read_movingai_map(ok.path()).occupied_count() == 1);
}

TEST_CASE("a malformed MovingAI scenario names the line and what was expected") {
    CHECK(read_movingai_scenario(TempFile("ok.scen", "version 1\n" + kQuery + "\n" + kQuery).path()).size() == 2);
    CHECK(scen_error("version 1\n0\tm.map\t3\t2\t0\t0\t2\t1\n") ==
          ":2: expected 9 fields (bucket, map, map width, map height, start x, start y, goal x, goal y, optimal "
          "length), got 8 in '0\tm.map\t3\t2\t0\t0\t2\t1'");
    CHECK(scen_error(kQuery + "0\tm.map\t3\t2\tone\t0\t2\t1\t2.4\n") == ":2: expected an integer start x, got 'one'");
    CHECK(scen_error("0\tm.map\t3\t2\t0\t0\t2\t1\tfar\n") == ":1: expected a finite optimal length >= 0, got 'far'");
    CHECK(scen_error("0\tm.map\t3\t2\t0\t0\t2\t1\t-1\n") == ":1: expected a finite optimal length >= 0, got '-1'");
    CHECK(scen_error("0\tm.map\t3\t2\t0\t0\t3\t1\t2\n") == ":1: expected a goal inside the 3 x 2 map, got (3, 1)");
    CHECK(scen_error("0\tm.map\t3\t2\t-1\t0\t2\t1\t2\n") == ":1: expected a start inside the 3 x 2 map, got (-1, 0)");
    CHECK(scen_error("0\tm.map\t0\t2\t0\t0\t0\t1\t2\n") == ":1: expected a map size >= 1, got 0 x 2");
    CHECK(scen_error(kQuery + "version 1\n") ==
          ":2: expected 9 fields (bucket, map, map width, map height, start x, start y, goal x, goal y, optimal "
          "length), got 2 in 'version 1'");
}
