// Files the tests read whole (URDFs, libraries, a tool's output).
#pragma once

#include <string>

namespace stride::test {

/// The whole contents of `path` ("" when it cannot be read, which the caller's checks then see).
std::string read_text_file(const std::string& path);

}  // namespace stride::test
