#pragma once
// The command line of both benchmark executables (gridnav_bench, gridnav_plan_bench), parsed by
// CLI11: a subcommand and its options. A command line that does not parse (an unknown command or
// option, a value that is not a number, a missing required option) ends the process with exit code 2
// and CLI11's message on stderr, so that a mistyped option in a driver fails the benchmark instead of
// measuring something else with a default.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace gridnav::bench_cli {

constexpr int kUsageError = 2;  // a command line that does not parse (argparse's code too)
constexpr int kRunError = 1;    // a command that parsed but failed

// Every option's default in --help, and exactly one subcommand. Call before adding subcommands,
// which copy their parent's option defaults when they are created.
inline void configure(CLI::App& app) {
    app.option_defaults()->always_capture_default();
    app.require_subcommand(1);
}

// A check that a name is one `parse` accepts; `parse` throws std::invalid_argument (whose message
// becomes CLI11's) for any other. The command then parses the checked name again: the names stay
// in one place, next to what they mean.
template <class Parse>
CLI::Validator accepted_by(Parse parse, std::string description) {
    return CLI::Validator(
        [parse](std::string& name) {
            try {
                parse(name);
                return std::string();
            } catch (const std::invalid_argument& e) {
                return std::string(e.what());
            }
        },
        std::move(description));
}

// The value of `text` when all of it is one finite number.
inline std::optional<double> finite_number(const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

// A check that a value is a finite number that `accept`s, for sizes, counts and seeds. CLI11's own
// PositiveNumber is a Range whose message spells out the largest double.
template <class Accept>
CLI::Validator number_check(Accept accept, const std::string& requirement, const std::string& name) {
    return CLI::Validator(
        [accept, requirement](std::string& text) {
            const std::optional<double> value = finite_number(text);
            return value && accept(*value) ? std::string() : "'" + text + "' is not " + requirement;
        },
        name, name);
}

inline const CLI::Validator kPositive = number_check([](double v) { return v > 0; }, "a positive number", "POSITIVE");
inline const CLI::Validator kNonNegative =
    number_check([](double v) { return v >= 0; }, "a number >= 0", "NONNEGATIVE");

// A required option taking a comma-separated list of positive numbers: the points of a sweep.
template <class T>
CLI::Option* add_positive_list(CLI::App& command, const std::string& name, std::vector<T>& values,
                               const std::string& description) {
    return command.add_option(name, values, description)->required()->delimiter(',')->check(kPositive);
}

// Parses argv into `app`'s options, then returns run()'s exit code: --help prints and returns 0, a
// command line that does not parse returns kUsageError, a run that throws kRunError (each with its
// message on stderr).
template <class Run>
int parse_and_run(CLI::App& app, int argc, char** argv, Run&& run) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help
        std::cerr << app.get_name() << ": ";  // which executable, in a driver's error message
        app.exit(e);
        return kUsageError;
    }
    try {
        return run();
    } catch (const std::exception& e) {
        std::cerr << app.get_name() << ": " << e.what() << "\n";
        return kRunError;
    }
}

}  // namespace gridnav::bench_cli
