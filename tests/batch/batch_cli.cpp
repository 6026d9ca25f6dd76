#include "tests/batch/batch_cli.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "tests/cli/scratch_dir.hpp"

extern char** environ;

namespace herbert::test_support {
std::vector<std::string> tableRows(const std::filesystem::path& db, const std::string& query) {
  sqlite3* handle = nullptr;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(handle);
    throw std::runtime_error("cannot open " + db.string());
  }
  sqlite3_busy_timeout(handle, 10000);  // the batch may be committing a row this moment
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(handle, query.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    const std::string message = sqlite3_errmsg(handle);
    sqlite3_close(handle);
    throw std::runtime_error(db.string() + ": " + query + ": " + message);
  }
  std::vector<std::string> rows;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    std::string row;
    for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
      if (c > 0) row += '|';
      if (sqlite3_column_type(stmt, c) == SQLITE_FLOAT) {
        char text[32];
        std::snprintf(text, sizeof text, "%.17g", sqlite3_column_double(stmt, c));
        row += text;
      } else {
        const auto* text = sqlite3_column_text(stmt, c);
        row += text ? reinterpret_cast<const char*>(text) : "NULL";
      }
    }
    rows.push_back(row);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(handle);
  return rows;
}

std::vector<std::string> trialTable(const std::filesystem::path& db) {
  return tableRows(db, "SELECT * FROM trials ORDER BY trial_index");
}

pid_t startHerbert(const std::vector<std::string>& args) {
  std::vector<std::string> words = {HERBERT_CLI};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, HERBERT_CLI, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("posix_spawn " + std::string(HERBERT_CLI) + " failed");
  return pid;
}

}  // namespace herbert::test_support
