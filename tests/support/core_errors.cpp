#include "core_errors.h"

#include <algorithm>
#include <string>

namespace stride::test {
namespace {

std::vector<Status> g_reported;
std::vector<std::string> g_where;

void record(Status status, const char* where) {
  g_reported.push_back(status);
  g_where.emplace_back(where != nullptr ? where : "?");
}

}  // namespace

void CoreTest::SetUp() {
  g_reported.clear();
  g_where.clear();
  set_error_hook(&record);
}

void CoreTest::TearDown() {
  set_error_hook(nullptr);
  std::vector<Status> still_expected = expected_;
  for (std::size_t n = 0; n < g_reported.size(); ++n) {
    auto it = std::find(still_expected.begin(), still_expected.end(), g_reported[n]);
    if (it != still_expected.end()) {
      still_expected.erase(it);
    } else {
      ADD_FAILURE() << "unexpected core error " << to_string(g_reported[n]) << " at "
                    << g_where[n];
    }
  }
}

const std::vector<Status>& CoreTest::reported() const { return g_reported; }

}  // namespace stride::test
