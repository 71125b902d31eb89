#include "gridnav/memory_budget.hpp"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace gridnav {

namespace {

constexpr const char* kLimitVariable = "GRIDNAV_MEMORY_LIMIT";
constexpr std::uint64_t kUnknownMachineLimit = 4'000'000'000ULL;

// 0 = not yet decided: the default is read on first use, so that a bad GRIDNAV_MEMORY_LIMIT is
// reported by the call that needs it rather than when the library is loaded.
std::atomic<std::uint64_t> g_limit{0};

}  // namespace

std::uint64_t physical_memory_bytes() {
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page_size = sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || page_size <= 0) return 0;
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

std::uint64_t default_memory_limit() {
    if (const char* text = std::getenv(kLimitVariable); text != nullptr && *text != '\0') {
        return parse_bytes(text, kLimitVariable);
    }
    const std::uint64_t physical = physical_memory_bytes();
    return physical == 0 ? kUnknownMachineLimit : physical / 2;
}

std::uint64_t memory_limit() {
    std::uint64_t limit = g_limit.load();
    if (limit == 0) {
        limit = default_memory_limit();
        std::uint64_t expected = 0;
        if (!g_limit.compare_exchange_strong(expected, limit)) limit = expected;
    }
    return limit;
}

void set_memory_limit(std::uint64_t bytes) { g_limit.store(bytes == 0 ? default_memory_limit() : bytes); }

void require_memory(double bytes, const std::string& what, const char* caller) {
    const std::uint64_t limit = memory_limit();
    if (!(bytes <= static_cast<double>(limit))) {
        throw MemoryLimitError(std::string(caller) + ": " + what + " needs " + format_bytes(bytes) +
                               " of memory; the limit is " + format_bytes(static_cast<double>(limit)) +
                               " (gridnav.set_memory_limit or " + kLimitVariable + ")");
    }
}

std::string format_bytes(double bytes) {
    static const char* const kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
    if (!std::isfinite(bytes)) return "more than 1000 EB";
    std::size_t unit = 0;
    while (bytes >= 999.5 && unit + 1 < std::size(kUnits)) {
        bytes /= 1000.0;
        ++unit;
    }
    char buf[48];
    if (unit == 0) {
        std::snprintf(buf, sizeof buf, "%.0f B", bytes);
    } else {
        std::snprintf(buf, sizeof buf, "%.*f %s", bytes < 9.995 ? 2 : bytes < 99.95 ? 1 : 0, bytes, kUnits[unit]);
    }
    return buf;
}

std::uint64_t parse_bytes(const std::string& text, const char* what) {
    auto fail = [&]() -> std::uint64_t {
        throw std::invalid_argument(std::string(what) + " must be a positive number of bytes, optionally with a unit "
                                    "(B, kB, MB, GB, TB; e.g. 8GB), got '" + text + "'");
    };
    const char* begin = text.c_str();
    char* end = nullptr;
    const double number = std::strtod(begin, &end);
    if (end == begin) return fail();
    std::string unit;
    for (const char* p = end; *p != '\0'; ++p) {
        if (!std::isspace(static_cast<unsigned char>(*p))) unit += static_cast<char>(std::toupper(static_cast<unsigned char>(*p)));
    }
    double scale = 0.0;
    if (unit.empty() || unit == "B") scale = 1.0;
    else if (unit == "K" || unit == "KB") scale = 1e3;
    else if (unit == "M" || unit == "MB") scale = 1e6;
    else if (unit == "G" || unit == "GB") scale = 1e9;
    else if (unit == "T" || unit == "TB") scale = 1e12;
    else return fail();
    const double bytes = number * scale;
    if (!std::isfinite(bytes) || bytes < 1.0 || bytes > 1.8e19) return fail();
    return static_cast<std::uint64_t>(bytes);
}

}  // namespace gridnav
