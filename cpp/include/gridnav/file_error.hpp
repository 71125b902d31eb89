#pragma once
// The error of every file reader of the library (MovingAI maps and scenarios; later CARMEN and ROS
// maps): a file that cannot be opened is a FileOpenError, told apart from a malformed file
// (std::invalid_argument), so that the bindings can raise OSError for the one and ValueError for the
// other.
#include <stdexcept>
#include <string>

namespace gridnav {

// A file that could not be opened for reading. what() names the file, what it was to be read as and
// the system's reason; error_code() is the errno value (0 when the system gave none).
class FileOpenError : public std::runtime_error {
public:
    FileOpenError(const std::string& path, const std::string& description, int error_code);

    const std::string& path() const { return path_; }
    // What was being opened, e.g. "cannot open MovingAI map".
    const std::string& description() const { return description_; }
    int error_code() const { return error_code_; }

private:
    std::string path_;
    std::string description_;
    int error_code_;
};

}  // namespace gridnav
