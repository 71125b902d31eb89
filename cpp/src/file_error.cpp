#include "gridnav/file_error.hpp"

#include <cstring>

namespace gridnav {

FileOpenError::FileOpenError(const std::string& path, const std::string& description, int error_code)
    : std::runtime_error(description + " " + path +
                         (error_code != 0 ? ": " + std::string(std::strerror(error_code)) : std::string())),
      path_(path),
      description_(description),
      error_code_(error_code) {}

}  // namespace gridnav
