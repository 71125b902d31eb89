#pragma once
// The memory limit: the most bytes any one grid, scratch buffer, output array or planner tree of
// gridnav may take. Everything that allocates in proportion to its input asks require_memory()
// first, so that a request that cannot be met is refused with a message saying how much it would
// need, instead of failing inside the allocator (std::bad_alloc) or driving the machine into swap.
//
// The limit starts as GRIDNAV_MEMORY_LIMIT when that environment variable is set (a number of bytes,
// optionally with a decimal unit: "512MB", "8GB", "1.5e9"), otherwise half of the machine's physical
// memory; set_memory_limit() changes it for the process. It bounds each allocation, not their sum.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace gridnav {

// A request beyond the limit. An invalid_argument, so that the bindings (and every caller that
// treats bad input alike) report it as a bad argument: the input asks for too much.
class MemoryLimitError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// Bytes of physical memory of the machine (sysconf); 0 when the system does not say.
std::uint64_t physical_memory_bytes();
// The limit a process starts with: GRIDNAV_MEMORY_LIMIT, or half of the physical memory (4 GB when
// that is unknown). Throws std::invalid_argument naming the variable when it is set but not a
// positive number of bytes.
std::uint64_t default_memory_limit();
// The limit in force (default_memory_limit() until set_memory_limit is called).
std::uint64_t memory_limit();
// Sets the limit; 0 restores default_memory_limit().
void set_memory_limit(std::uint64_t bytes);

// Throws MemoryLimitError when `bytes` exceeds the limit: "<caller>: <what> needs 4.00 TB of memory;
// the limit is 12.0 GB (...)". `bytes` is a double so that a product of sizes cannot overflow before
// it is compared.
void require_memory(double bytes, const std::string& what, const char* caller);

// "4.00 TB", "12.0 GB", "512 B": three significant digits in decimal units (1 GB = 10^9 bytes).
std::string format_bytes(double bytes);
// A byte count as written in GRIDNAV_MEMORY_LIMIT: "8GB", "512 MB", "1e9", "4096"; throws
// std::invalid_argument (naming `what`) for anything else, zero, a negative or a non-finite amount.
std::uint64_t parse_bytes(const std::string& text, const char* what);

}  // namespace gridnav
