#include "gs/scout/recoverer.h"

#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace gs {

namespace {

bool on_grid(Cell c, int grid) { return c.row < grid && c.col < grid; }

// One move by the rules a scout knows: walls only. A garbage cell off the grid
// has no neighbours to move to, so it stays put (gs::moved would step it back on).
Cell step_within(Cell from, Action a, int grid) {
  if (!on_grid(from, grid)) return from;
  return moved(from, a, grid).value_or(from);
}

Cell cell_of(const uint8_t* fields, int field) { return Cell{fields[field], fields[field + 1]}; }

void put_cell(Fields& fields, int field, Cell c) {
  fields[static_cast<size_t>(field)] = c.row;
  fields[static_cast<size_t>(field) + 1] = c.col;
}

// The item nearest to `from`, the first on ties; items_begin holds `items` cells.
Cell nearest_item(Cell from, const uint8_t* items_begin, int items) {
  Cell best = cell_of(items_begin, 0);
  double best_distance = euclidean(from, best);
  for (int j = 1; j < items; ++j) {
    const Cell item = cell_of(items_begin, 2 * j);
    const double distance = euclidean(from, item);
    if (distance < best_distance) {
      best_distance = distance;
      best = item;
    }
  }
  return best;
}

// Where a scout would be after `steps` greedy steps toward target: each step the
// first of Up, Left, Right, Down, Stay whose cell is nearest the target.
Cell walk_toward(Cell from, Cell target, int steps, int grid) {
  for (int s = 0; s < steps; ++s) {
    Cell best = from;
    double best_distance = std::numeric_limits<double>::infinity();
    for (int a = 0; a < kActionCount; ++a) {
      const Cell next = step_within(from, action_from_index(a), grid);
      const double distance = euclidean(next, target);
      if (distance < best_distance) {
        best_distance = distance;
        best = next;
      }
    }
    // Staying is best only when no move gets closer; nothing changes after that.
    if (best == from) break;
    from = best;
  }
  return from;
}

// Checked before any member is sized by it.
const WorldSpec& validated(const WorldSpec& shape) {
  const auto errors = validate(shape);
  if (!errors.empty()) throw std::invalid_argument(errors.front().key + ": " + errors.front().message);
  return shape;
}

}  // namespace

AnchorTally::AnchorTally(int key_bytes) : key_bytes_(key_bytes) {
  if (key_bytes < 1) throw std::invalid_argument("AnchorTally: key_bytes must be at least 1");
}

void AnchorTally::clear() {
  keys_.clear();
  counts_.clear();
  anchor_ = -1;
}

void AnchorTally::add(const uint8_t* key, int weight) {
  const auto width = static_cast<size_t>(key_bytes_);
  const int distinct = static_cast<int>(counts_.size());
  int index = 0;
  while (index < distinct && std::memcmp(&keys_[static_cast<size_t>(index) * width], key, width) != 0) ++index;
  if (index == distinct) {
    keys_.insert(keys_.end(), key, key + width);
    counts_.push_back(0);
  }
  counts_[static_cast<size_t>(index)] += weight;
  // Counts only grow, so the new maximum is either the old anchor or this key;
  // among equals the earlier key (smaller index) wins.
  if (anchor_ < 0) {
    anchor_ = index;
    return;
  }
  const int count = counts_[static_cast<size_t>(index)];
  const int anchor_count = counts_[static_cast<size_t>(anchor_)];
  if (count > anchor_count || (count == anchor_count && index < anchor_)) anchor_ = index;
}

const uint8_t* AnchorTally::anchor() const {
  return anchor_ < 0 ? nullptr : &keys_[static_cast<size_t>(anchor_) * static_cast<size_t>(key_bytes_)];
}

MessageRecoverer::MessageRecoverer(const WorldSpec& shape, int self_index, RecovererParams params)
    : shape_(validated(shape)),
      self_index_(self_index),
      params_(params),
      field_count_(shape_.field_count()),
      guide_anchor_(2),
      item_anchor_(2 * shape_.items) {
  if (self_index < 0 || self_index >= shape.scouts)
    throw std::invalid_argument("MessageRecoverer: scout index " + std::to_string(self_index) + " outside [0, " +
                                std::to_string(shape.scouts) + ")");
  if (params.history < 0)
    throw std::invalid_argument("history: must be at least 0, got " + std::to_string(params.history));
  if (params.valid_weight < 1)
    throw std::invalid_argument("valid_weight: must be at least 1, got " + std::to_string(params.valid_weight));
  const auto slots = static_cast<size_t>(params.history);
  history_fields_.resize(slots * static_cast<size_t>(field_count_));
  history_passed_.resize(slots);
  history_actions_.resize(slots);
}

void MessageRecoverer::reset() {
  guide_anchor_.clear();
  item_anchor_.clear();
  history_size_ = 0;
  history_next_ = 0;
}

int MessageRecoverer::slot(int k) const {
  return (history_next_ - history_size_ + k + params_.history) % params_.history;
}

Cell MessageRecoverer::cell_at(int k, int field) const {
  return cell_of(&history_fields_[static_cast<size_t>(slot(k)) * static_cast<size_t>(field_count_)], field);
}

Fields MessageRecoverer::recover(const Message& received) {
  Fields out;
  recover(received, out);
  return out;
}

void MessageRecoverer::recover(const Message& received, Fields& out) {
  if (static_cast<int>(received.fields.size()) != field_count_)
    throw std::invalid_argument("MessageRecoverer::recover: " + std::to_string(received.fields.size()) +
                                " fields, the shape has " + std::to_string(field_count_));
  out = received.fields;
  const bool passed = received.verdict != Verdict::Failed;
  const int weight = passed ? params_.valid_weight : 1;
  const int guide_field = WorldSpec::guide_field();
  const int items_field = shape_.item_field(0);
  const auto item_bytes = static_cast<size_t>(2 * shape_.items);
  guide_anchor_.add(&received.fields[static_cast<size_t>(guide_field)], weight);
  item_anchor_.add(&received.fields[static_cast<size_t>(items_field)], weight);
  if (passed) return;

  std::memcpy(&out[static_cast<size_t>(guide_field)], guide_anchor_.anchor(), 2);
  std::memcpy(&out[static_cast<size_t>(items_field)], item_anchor_.anchor(), item_bytes);
  if (history_size_ == 0) return;

  const int grid = shape_.grid;
  const int own_field = WorldSpec::scout_field(self_index_);
  int recall = history_size_ - 1;
  while (recall >= 0 && history_passed_[static_cast<size_t>(slot(recall))] == 0) --recall;

  if (recall < 0) {
    // One-step recall: the newest entry's own cell, moved by its action.
    const int newest = history_size_ - 1;
    put_cell(out, own_field,
             step_within(cell_at(newest, own_field), history_actions_[static_cast<size_t>(slot(newest))], grid));
    return;
  }

  // Entry `recall` is step r, the newest entry step t-1: t - r actions, t - r steps.
  Cell own = cell_at(recall, own_field);
  for (int k = recall; k < history_size_; ++k)
    own = step_within(own, history_actions_[static_cast<size_t>(slot(k))], grid);
  put_cell(out, own_field, own);

  const int steps = history_size_ - recall;
  const uint8_t* items = &out[static_cast<size_t>(items_field)];
  for (int j = 0; j < shape_.scouts; ++j) {
    if (j == self_index_) continue;
    const int field = WorldSpec::scout_field(j);
    const Cell start = cell_at(recall, field);
    put_cell(out, field, walk_toward(start, nearest_item(start, items, shape_.items), steps, grid));
  }
}

void MessageRecoverer::remember(const Fields& used, bool check_passed, Action taken) {
  if (static_cast<int>(used.size()) != field_count_)
    throw std::invalid_argument("MessageRecoverer::remember: " + std::to_string(used.size()) +
                                " fields, the shape has " + std::to_string(field_count_));
  if (params_.history == 0) return;
  const auto at = static_cast<size_t>(history_next_);
  std::memcpy(&history_fields_[at * static_cast<size_t>(field_count_)], used.data(),
              static_cast<size_t>(field_count_));
  history_passed_[at] = check_passed ? 1 : 0;
  history_actions_[at] = taken;
  history_next_ = (history_next_ + 1) % params_.history;
  if (history_size_ < params_.history) ++history_size_;
}

}  // namespace gs
