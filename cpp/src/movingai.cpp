#include "gridnav/movingai.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

#include "gridnav/grid_geometry.hpp"

namespace gridnav {

namespace {

// A line as an error message quotes it: in quotes, long lines cut short.
// The start of a line for a message, quoted, with every byte that is not printable ASCII or a tab as \xNN:
// a damaged file's bytes must not make the message itself invalid text (Python could not decode it).
std::string excerpt(const std::string& text) {
    constexpr std::size_t kMax = 40;
    std::string out = "'";
    for (std::size_t i = 0; i < text.size() && i < kMax; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if ((c >= 0x20 && c < 0x7f) || c == '\t') {
            out += static_cast<char>(c);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        }
    }
    return out + (text.size() > kMax ? "...'" : "'");
}

std::vector<std::string> fields_of(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> fields;
    for (std::string f; in >> f;) fields.push_back(f);
    return fields;
}

// The whole text as a number, or nothing: std::from_chars, so that no locale changes the reading.
template <class T>
std::optional<T> number_of(const std::string& text) {
    T value{};
    const char* end = text.data() + text.size();
    const std::from_chars_result r = std::from_chars(text.data(), end, value);
    if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
    return value;
}

// The lines of a text file, numbered from 1, without their "\n" or "\r\n"; and the errors that name
// a line of it.
class LineReader {
public:
    LineReader(const std::string& path, const char* description) : path_(path) {
        std::error_code ec;
        // A directory opens as a stream on Linux and then reads nothing: refuse it as open(2) would.
        if (std::filesystem::is_directory(path, ec)) throw FileOpenError(path, description, EISDIR);
        errno = 0;
        in_.open(path);
        if (!in_) throw FileOpenError(path, description, errno);
    }

    bool next(std::string& line) {
        if (!std::getline(in_, line)) return false;
        ++number_;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        return true;
    }

    [[noreturn]] void fail(const std::string& expected, const std::string& got) const {
        throw std::invalid_argument(path_ + ":" + std::to_string(number_) + ": expected " + expected + ", got " + got);
    }

    // For a file that ends too early: names the line after the last one.
    [[noreturn]] void fail_at_end(const std::string& expected) const {
        throw std::invalid_argument(path_ + ":" + std::to_string(number_ + 1) + ": expected " + expected +
                                    ", got the end of the file");
    }

private:
    std::string path_;
    std::ifstream in_;
    int number_ = 0;
};

bool passable(char c) { return c == '.' || c == 'G' || c == 'S'; }

// The header up to and including its `map` line; returns (width, height).
std::pair<int, int> read_map_header(LineReader& in) {
    const std::string any = "'type octile', 'height H', 'width W' or 'map'";
    bool typed = false;
    std::optional<int> width, height;
    std::string line;
    while (true) {
        if (!in.next(line)) in.fail_at_end(any);
        const std::vector<std::string> f = fields_of(line);
        if (f.empty()) continue;
        if (f.size() == 1 && f[0] == "map") break;
        if (f.size() != 2) in.fail(any, excerpt(line));
        if (f[0] == "type") {
            if (f[1] != "octile") in.fail("'type octile'", excerpt(line));
            if (typed) in.fail("one 'type' line", "a second one");
            typed = true;
        } else if (f[0] == "width" || f[0] == "height") {
            std::optional<int>& size = f[0] == "width" ? width : height;
            if (size) in.fail("one '" + f[0] + "' line", "a second one");
            size = number_of<int>(f[1]);
            if (!size || *size < 1) in.fail("a whole number >= 1 after '" + f[0] + "'", excerpt(f[1]));
        } else {
            in.fail(any, excerpt(line));
        }
    }
    std::string missing;
    if (!typed) missing += " 'type octile'";
    if (!height) missing += " 'height H'";
    if (!width) missing += " 'width W'";
    if (!missing.empty()) in.fail("'type octile', 'height H' and 'width W' before 'map'", "no" + missing);
    return {*width, *height};
}

int integer_field(const LineReader& in, const std::string& text, const char* name) {
    const std::optional<int> v = number_of<int>(text);
    if (!v) in.fail(std::string("an integer ") + name, excerpt(text));
    return *v;
}

}  // namespace

OccupancyGrid read_movingai_map(const std::string& path) {
    LineReader in(path, "cannot open MovingAI map");
    const auto [width, height] = read_map_header(in);
    // The rows are read before the grid exists, so that a header claiming a huge map costs no more
    // memory than the file itself.
    std::vector<std::string> rows;
    std::string line;
    while (static_cast<int>(rows.size()) < height) {
        if (!in.next(line)) in.fail_at_end(std::to_string(height) + " map rows");
        if (static_cast<int>(line.size()) != width) {
            in.fail("a map row of " + std::to_string(width) + " cells", std::to_string(line.size()) + " cells");
        }
        rows.push_back(line);
    }
    while (in.next(line)) {
        if (!fields_of(line).empty()) in.fail("nothing after the " + std::to_string(height) + " map rows", excerpt(line));
    }
    OccupancyGrid grid(GridGeometry(width, height, 1.0, -0.5, -0.5));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) grid.data()(y, x) = passable(rows[y][static_cast<std::size_t>(x)]) ? 0 : 1;
    }
    return grid;
}

std::vector<MovingAIQuery> read_movingai_scenario(const std::string& path) {
    LineReader in(path, "cannot open MovingAI scenario");
    std::vector<MovingAIQuery> queries;
    bool first = true;
    std::string line;
    while (in.next(line)) {
        const std::vector<std::string> f = fields_of(line);
        if (f.empty()) continue;
        const bool version = first && f[0] == "version";
        first = false;
        if (version) continue;
        if (f.size() != 9) {
            in.fail("9 fields (bucket, map, map width, map height, start x, start y, goal x, goal y, optimal length)",
                    std::to_string(f.size()) + " in " + excerpt(line));
        }
        MovingAIQuery q;
        q.bucket = integer_field(in, f[0], "bucket");
        q.map = f[1];
        q.map_width = integer_field(in, f[2], "map width");
        q.map_height = integer_field(in, f[3], "map height");
        if (q.map_width < 1 || q.map_height < 1) in.fail("a map size >= 1", f[2] + " x " + f[3]);
        const int sx = integer_field(in, f[4], "start x"), sy = integer_field(in, f[5], "start y");
        const int gx = integer_field(in, f[6], "goal x"), gy = integer_field(in, f[7], "goal y");
        auto inside = [&](int x, int y, const char* what) {
            if (x < 0 || y < 0 || x >= q.map_width || y >= q.map_height) {
                in.fail(std::string(what) + " inside the " + f[2] + " x " + f[3] + " map",
                        "(" + std::to_string(x) + ", " + std::to_string(y) + ")");
            }
        };
        inside(sx, sy, "a start");
        inside(gx, gy, "a goal");
        const std::optional<double> length = number_of<double>(f[8]);
        if (!length || !std::isfinite(*length) || *length < 0.0) {
            in.fail("a finite optimal length >= 0", excerpt(f[8]));
        }
        q.start = Vector2(sx, sy);
        q.goal = Vector2(gx, gy);
        q.octile_length = *length;
        queries.push_back(q);
    }
    return queries;
}

}  // namespace gridnav
