#include "store/store_rows.h"

#include "store/store_access.h"
#include "store/table_catalogue.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/genome/genome_codec.h"
#include "engine/util/number_format.h"

#include "engine/util/hex.h"

namespace forage::store {

std::string Show(const Value& v) {
  if (std::holds_alternative<std::monostate>(v)) return "NULL";
  if (const auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) return FormatDouble(*d);
  return "'" + std::get<std::string>(v) + "'";
}

namespace {

std::string JsonNumber(double v) {
  return std::isfinite(v) ? FormatDouble(v) : "null";
}

std::string JsonPoints(const std::vector<Vec2>& points) {
  std::string s = "[";
  for (size_t i = 0; i < points.size(); ++i) {
    s += (i ? ", [" : "[") + JsonNumber(points[i][0]) + ", " + JsonNumber(points[i][1]) + "]";
  }
  return s + "]";
}

int64_t BitsOf(double v) {
  int64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

Value Optional(uint64_t id) {
  return id != 0 ? Value(static_cast<int64_t>(id)) : Value(std::monostate{});
}

}  // namespace

void TableRows::SortByKey() {
  auto less = [&](const Row& a, const Row& b) {
    for (size_t c = 0; c < key; ++c) {
      if (a[c] != b[c]) return a[c] < b[c];
    }
    return false;
  };
  std::stable_sort(rows.begin(), rows.end(), less);
}

TableRows EvaluationRows(int64_t run, const GenerationOutcome& o) {
  TableRows t = ShapeOf("evaluations");
  for (size_t i = 0; i < o.evaluated.size(); ++i) {
    const EvaluationResult& r = o.evaluations[i];
    int64_t absorbed = 0;
    for (const SimulationResult& s : r.simulations) absorbed += s.foods_absorbed;
    t.rows.push_back({run, int64_t{o.generation}, static_cast<int64_t>(o.evaluated[i]),
                      static_cast<int64_t>(o.food_seed), int64_t{r.valid ? 1 : 0},
                      r.valid ? Value(std::monostate{}) : Value(r.invalid_reason), r.fitness,
                      BitsOf(r.fitness), absorbed, Hex64(r.trajectory_hash),
                      int64_t{r.engine_version}});
  }
  return t;
}

TableRows ShapeOf(std::string_view name) {
  const StoredTable& table = StoredTableOf(name);
  return TableRows{std::string(table.name), table.SealedColumns(), table.key, {}};
}

std::string CheckpointsText(const std::vector<uint64_t>& checkpoints, CheckpointWidth width) {
  // Hex64 writes the most significant byte first, as forage_unhex stores it: the first bytes
  // of the hex are the first bytes of the stored blob.
  const size_t digits = 2 * static_cast<size_t>(width);
  std::string text = "[";
  for (size_t k = 0; k < checkpoints.size(); ++k)
    text += (k ? ", \"" : "\"") + Hex64(checkpoints[k]).substr(0, digits) + "\"";
  return text + "]";
}

bool CheckpointsAgree(const std::string& replayed, const std::string& stored) {
  // Both texts are '["<hex>", "<hex>", ...]' with every item of one text equally wide, and the
  // replayed items at least as wide as the stored ones.
  size_t a = 0, b = 0;
  for (;;) {
    const size_t qa = replayed.find('"', a), qb = stored.find('"', b);
    if (qa == std::string::npos || qb == std::string::npos) {
      return qa == std::string::npos && qb == std::string::npos;
    }
    const size_t ea = replayed.find('"', qa + 1), eb = stored.find('"', qb + 1);
    if (ea == std::string::npos || eb == std::string::npos) return false;
    const size_t na = ea - qa - 1, nb = eb - qb - 1;
    if (nb > na || replayed.compare(qa + 1, nb, stored, qb + 1, nb) != 0) return false;
    a = ea + 1;
    b = eb + 1;
  }
}

TableRows SimulationRows(int64_t run, const GenerationOutcome& o, CheckpointWidth width) {
  TableRows t = ShapeOf("simulations");
  for (size_t i = 0; i < o.evaluated.size(); ++i) {
    for (const SimulationResult& s : o.evaluations[i].simulations) {
      std::string w_s = "[";
      for (size_t k = 0; k < s.score.w_s.size(); ++k)
        w_s += (k ? ", " : "") + JsonNumber(s.score.w_s[k]);
      t.rows.push_back(
          {run, int64_t{o.generation}, static_cast<int64_t>(o.evaluated[i]), int64_t{s.index},
           std::isfinite(s.direction) ? Value(s.direction) : Value(std::monostate{}),
           JsonPoints(s.foods), int64_t{s.foods_absorbed}, int64_t{s.steps}, s.score.w_l, w_s + "]",
           s.score.w_r, s.score.w, s.score.log_w, std::string(Name(s.outcome)),
           int64_t{s.diverged_at_step}, Hex64(s.trajectory_hash),
           CheckpointsText(s.checkpoints, width), s.end_reason});
    }
  }
  return t;
}

TableRows SelectionRows(int64_t run, const GenerationOutcome& o) {
  TableRows t = ShapeOf("selections");
  for (size_t slot = 0; slot < o.survivors.size(); ++slot) {
    t.rows.push_back({run, int64_t{o.generation}, static_cast<int64_t>(slot),
                      static_cast<int64_t>(o.survivors[slot].organism),
                      std::string(Name(o.survivors[slot].method))});
  }
  return t;
}

TableRows RejectedDrawRows(int64_t run, const std::vector<RejectedDraw>& rejected) {
  TableRows t = ShapeOf("rejected_draws");
  for (const RejectedDraw& r : rejected) {
    t.rows.push_back({run, int64_t{r.generation}, int64_t{r.slot}, int64_t{r.attempt},
                      std::string(Name(r.op)), Optional(r.parent1), Optional(r.parent2), r.reason});
  }
  return t;
}

TableRows OrganismRows(int64_t run, uint32_t generation, const std::vector<Birth>& births) {
  TableRows t = ShapeOf("organisms");
  for (const Birth& b : births) {
    t.rows.push_back({static_cast<int64_t>(b.organism), run, int64_t{generation}, int64_t{b.slot},
                      ContentHash(*b.genome), std::string(Name(b.op)), Optional(b.parent1),
                      Optional(b.parent2), static_cast<int64_t>(b.key.root_seed),
                      static_cast<int64_t>(b.key.purpose), static_cast<int64_t>(b.key.id0),
                      static_cast<int64_t>(b.key.id1), static_cast<int64_t>(b.key.id2)});
  }
  return t;
}

TableRows MutationRows(const std::vector<Birth>& births) {
  TableRows t = ShapeOf("mutations");
  for (const Birth& b : births) {
    int64_t ordinal = 0;
    for (const auto* list : {&b.splice_events, &b.mutation_events}) {
      const std::string phase = list == &b.splice_events ? "splice" : "mutation";
      for (const MutationEvent& e : *list) {
        t.rows.push_back({static_cast<int64_t>(b.organism), ordinal++, phase, e.site,
                          std::string(Name(e.kind)), e.old_value, e.new_value});
      }
    }
  }
  return t;
}

TableRows PopulationRows(int64_t run, uint32_t generation, const std::vector<Member>& population) {
  TableRows t = ShapeOf("population");
  for (size_t slot = 0; slot < population.size(); ++slot) {
    t.rows.push_back({run, int64_t{generation}, static_cast<int64_t>(slot),
                      static_cast<int64_t>(population[slot].organism)});
  }
  return t;
}

TableRows GenerationRows(int64_t run, uint32_t generation, uint64_t food_seed,
                         const EvaluationSpec& spec) {
  // The food positions an organism standing at the origin meets: per simulation, every food of
  // the sequence (each placed from the origin; later ones depend on where the organism is).
  EvaluationSpec s = spec;
  s.food_seed = food_seed;
  std::string json = "[";
  for (uint32_t sim = 0; sim < s.simulations(); ++sim) {
    std::vector<Vec2> foods;
    for (uint32_t f = 0; f < s.foods_per_simulation; ++f)
      foods.push_back(PlaceFood(s, sim, f, {0, 0}));
    json += (sim ? ", " : "") + JsonPoints(foods);
  }
  TableRows t = ShapeOf("generations");
  t.rows.push_back({run, int64_t{generation}, static_cast<int64_t>(food_seed), json + "]"});
  return t;
}

Status InsertRows(Database& db, const TableRows& rows) {
  if (rows.rows.empty()) return Status::Ok();
  std::string sql = "INSERT INTO " + rows.table + " (";
  std::string marks;
  for (size_t c = 0; c < rows.columns.size(); ++c) {
    sql += (c ? ", " : "") + rows.columns[c];
    marks += c ? ", ?" : "?";
  }
  sql += ") VALUES (" + marks + ")";
  Result<Statement> s = db.Prepare(sql);
  if (!s.ok()) return s.status();
  for (const Row& row : rows.rows) {
    if (row.size() != rows.columns.size()) {
      return Status::Internal(rows.table + ": a row of " + std::to_string(row.size()) +
                              " value(s) for " + std::to_string(rows.columns.size()) +
                              " column(s)");
    }
    for (size_t c = 0; c < row.size(); ++c) {
      const int index = static_cast<int>(c + 1);
      std::visit(
          [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, std::monostate>) {
              s->BindNull(index);
            } else if constexpr (std::is_same_v<T, std::string>) {
              s->Bind(index, std::string_view(v));
            } else {
              s->Bind(index, v);
            }
          },
          row[c]);
    }
    if (Status st = s->Run(); !st.ok()) return st;
  }
  return Status::Ok();
}

Result<TableRows> StoredRows(Database& db, const std::string& table,
                             const std::vector<std::string>& columns, const std::string& where,
                             const std::vector<int64_t>& params) {
  TableRows t{table, columns, 1, {}};
  // Ordered by every column, which is key order: the key columns lead and keys are distinct.
  std::string list;
  for (size_t c = 0; c < columns.size(); ++c) list += (c ? ", " : "") + columns[c];
  Result<Statement> s =
      db.Prepare("SELECT " + list + " FROM " + table + " WHERE " + where + " ORDER BY " + list);
  if (!s.ok()) return s.status();
  for (size_t i = 0; i < params.size(); ++i) s->Bind(static_cast<int>(i + 1), params[i]);
  for (;;) {
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    t.rows.push_back(RowValues(*s));
  }
  return t;
}

Row RowValues(const Statement& s) {
  Row values;
  for (int c = 0; c < s.ColumnCount(); ++c) {
    switch (s.ColumnType(c)) {
      case SQLITE_INTEGER:
        values.emplace_back(s.Int(c));
        break;
      case SQLITE_FLOAT:
        values.emplace_back(s.Real(c));
        break;
      case SQLITE_NULL:
        values.emplace_back(std::monostate{});
        break;
      case SQLITE_BLOB:
        values.emplace_back("x'" + HexBytes(s.Blob(c)) + "'");
        break;
      default:
        values.emplace_back(s.Text(c));
        break;
    }
  }
  return values;
}

Result<TableRows> StoredRows(LineageStore& store, const TableRows& shape, const std::string& where,
                             const std::vector<int64_t>& params) {
  return StoredRows(StoreAccess::Db(store), shape.table, shape.columns, where, params);
}

}  // namespace forage::store
