#include "batch/results_db.hpp"

#include <sqlite3.h>

#include <charconv>
#include <nlohmann/json.hpp>

namespace herbert::batch {
namespace {

/// Written to meta as `format`: a database of another layout is refused, not misread.
constexpr const char* kFormat = "herbert-batch-1";

/// A prepared statement, finalised when it goes out of scope.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) fail("prepare '" + sql + "'");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, const std::string& text) {
    check(sqlite3_bind_text(stmt_, i, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bind(int i, double value) {
    check(sqlite3_bind_double(stmt_, i, value));
    return *this;
  }
  Statement& bind(int i, std::int64_t value) {
    check(sqlite3_bind_int64(stmt_, i, value));
    return *this;
  }
  /// true while there is a row to read.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail("step");
    return false;
  }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(stmt_, column);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }

 private:
  void check(int rc) const {
    if (rc != SQLITE_OK) fail("bind");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(std::string("sqlite: ") + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

std::uint64_t parseSeed(const std::string& text) {
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (ec != std::errc() || end != text.data() + text.size()) throw std::runtime_error("seed '" + text + "' is not a whole number");
  return seed;
}

std::string measuresJson(const std::vector<Measure>& measures) {
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  for (const auto& m : measures) json.push_back({{"name", m.name}, {"value", m.value}});
  return json.dump();
}

std::vector<Measure> measuresFromJson(const std::string& text) {
  std::vector<Measure> measures;
  for (const auto& m : nlohmann::json::parse(text)) measures.push_back({m.at("name").get<std::string>(), m.at("value").get<double>()});
  return measures;
}

}  // namespace

ResultsDb::ResultsDb(const std::string& path, Mode mode) {
  const int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw ResultsDbError(path + ": cannot be opened as a results database: " + message);
  }
  // A waiting writer or reader (a test looking on) retries instead of failing at once.
  sqlite3_busy_timeout(db_, 10000);
  try {
    if (mode == Mode::ReadWrite) {
      // WAL: each commit is one append that survives the process being killed, and readers do
      // not block the batch. NORMAL sync loses nothing on a process crash (only on power loss).
      exec("PRAGMA journal_mode=WAL");
      exec("PRAGMA synchronous=NORMAL");
      exec("CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
      exec("CREATE TABLE IF NOT EXISTS trials(trial_index INTEGER PRIMARY KEY, seed TEXT NOT NULL, "
           "outcome TEXT NOT NULL, reason TEXT NOT NULL, sim_time_s REAL NOT NULL, steps INTEGER NOT NULL, "
           "trace_digest TEXT NOT NULL, measures TEXT NOT NULL)");
      exec("CREATE TABLE IF NOT EXISTS wall_times(trial_index INTEGER PRIMARY KEY, wall_time_s REAL NOT NULL)");
    }
    const auto format = meta("format");
    if (format && *format != kFormat) throw ResultsDbError(path + ": a results database of format '" + *format + "', not " + kFormat);
  } catch (const std::runtime_error& e) {
    sqlite3_close(db_);
    // "file is not a database" and missing tables alike mean this is not ours.
    if (dynamic_cast<const ResultsDbError*>(&e)) throw;
    throw ResultsDbError(path + ": not a herbert results database (" + e.what() + ")");
  }
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

void ResultsDb::exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : "unknown error";
    sqlite3_free(message);
    throw std::runtime_error("sqlite: " + sql + ": " + text);
  }
}

std::optional<std::string> ResultsDb::meta(const std::string& key) const {
  Statement select(db_, "SELECT value FROM meta WHERE key = ?");
  select.bind(1, key);
  if (!select.step()) return std::nullopt;
  return select.text(0);
}

std::optional<BatchIdentity> ResultsDb::identity() const {
  if (!meta("format")) return std::nullopt;
  BatchIdentity identity;
  identity.scenario = meta("scenario").value_or("");
  identity.scenario_file = meta("scenario_file").value_or("");
  identity.scenario_digest = meta("scenario_digest").value_or("");
  identity.seed = parseSeed(meta("seed").value_or(""));
  identity.boards_off = nlohmann::json::parse(meta("boards_off").value_or("[]")).get<std::vector<std::string>>();
  identity.experiment = experimentFromJson(meta("experiment").value_or("{}"));
  return identity;
}

Shard ResultsDb::shard() const {
  Shard shard;
  if (const auto text = meta("shard")) {
    const auto slash = text->find('/');
    shard.index = std::stoll(text->substr(0, slash));
    shard.count = std::stoll(text->substr(slash + 1));
  }
  return shard;
}

void ResultsDb::setIdentity(const BatchIdentity& identity, const Shard& shard) {
  exec("BEGIN IMMEDIATE");
  const auto put = [&](const std::string& key, const std::string& value) {
    Statement insert(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)");
    insert.bind(1, key).bind(2, value).step();
  };
  put("format", kFormat);
  put("scenario", identity.scenario);
  put("scenario_file", identity.scenario_file);
  put("scenario_digest", identity.scenario_digest);
  put("seed", std::to_string(identity.seed));
  put("boards_off", nlohmann::json(identity.boards_off).dump());
  put("experiment", experimentJson(identity.experiment));
  put("shard", shard.text());
  exec("COMMIT");
}

std::set<std::int64_t> ResultsDb::finishedTrials() const {
  std::set<std::int64_t> done;
  Statement select(db_, "SELECT trial_index FROM trials");
  while (select.step()) done.insert(select.integer(0));
  return done;
}

void ResultsDb::insert(const TrialRecord& record) {
  exec("BEGIN IMMEDIATE");
  try {
    Statement trial(db_, "INSERT INTO trials(trial_index, seed, outcome, reason, sim_time_s, steps, trace_digest, measures) "
                         "VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    trial.bind(1, record.index)
        .bind(2, std::to_string(record.seed))
        .bind(3, record.outcome)
        .bind(4, record.reason)
        .bind(5, record.sim_time_s)
        .bind(6, record.steps)
        .bind(7, record.trace_digest)
        .bind(8, measuresJson(record.measures))
        .step();
    Statement wall(db_, "INSERT INTO wall_times(trial_index, wall_time_s) VALUES (?, ?)");
    wall.bind(1, record.index).bind(2, record.wall_time_s).step();
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
  exec("COMMIT");
}

std::vector<TrialRecord> ResultsDb::records() const {
  std::vector<TrialRecord> records;
  Statement select(db_, "SELECT t.trial_index, t.seed, t.outcome, t.reason, t.sim_time_s, t.steps, t.trace_digest, "
                        "t.measures, coalesce(w.wall_time_s, 0) FROM trials t LEFT JOIN wall_times w "
                        "ON w.trial_index = t.trial_index ORDER BY t.trial_index");
  while (select.step()) {
    TrialRecord r;
    r.index = select.integer(0);
    r.seed = parseSeed(select.text(1));
    r.outcome = select.text(2);
    r.reason = select.text(3);
    r.sim_time_s = select.real(4);
    r.steps = select.integer(5);
    r.trace_digest = select.text(6);
    r.measures = measuresFromJson(select.text(7));
    r.wall_time_s = select.real(8);
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace herbert::batch
