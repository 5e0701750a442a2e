#include "frame_command.h"

#include <cstdio>
#include <sstream>
#include <string>

#include "cli/cli.h"
#include "gs/base/spec.h"
#include "gs/link/codec.h"

namespace gs {

const char* const kFrameUsage =
    "usage: gsctl frame encode --state \"R,C R,C ...\" [--reward N] [shape] [--check C] [--explain]\n"
    "       gsctl frame decode BITS [shape] [--check C] [--explain]\n"
    "  A link frame of the paper's layout, bit by bit. Exit status: 0; 1 when decode's check\n"
    "  fails; 2 on bad input.\n"
    "  --state       the guide, each scout, then each item, as row,col\n"
    "  --reward N    the team reward the frame carries (default 0)\n"
    "  shape:        --scenario finding_treat|spread (default finding_treat; sets grid, scouts, items),\n"
    "                --grid K --scouts M --items T to override it\n"
    "  --check C     crc8, checksum or none (default crc8)\n"
    "  --explain     label every field of the frame\n";

namespace {

struct FrameShape {
  WorldSpec spec;
  FrameLayout layout;
};

FrameShape shape_from(const cli::Args& args) {
  Scenario scenario{};
  const std::string name = args.value_or("scenario", "finding_treat");
  if (!parse_scenario(name, scenario))
    throw cli::UsageError("--scenario: '" + name + "' is not a scenario (finding_treat, spread)");
  WorldSpec spec = WorldSpec::defaults(scenario);
  spec.grid = static_cast<int>(args.integer("grid", spec.grid, 1, kMaxGrid));
  spec.scouts = static_cast<int>(args.integer("scouts", spec.scouts, 1, kMaxFields));
  spec.items = static_cast<int>(args.integer("items", spec.items, 1, kMaxFields));
  if (const auto errors = validate(spec); !errors.empty())
    throw cli::UsageError("--" + errors.front().key + ": " + errors.front().message);
  Check check{};
  const std::string check_text = args.value_or("check", "crc8");
  if (!parse_check(check_text, check))
    throw cli::UsageError("--check: '" + check_text + "' is not a check (crc8, checksum, none)");
  return {spec, FrameLayout{spec.field_count(), check}};
}

std::string item_label(const WorldSpec& spec) { return spec.scenario == Scenario::Spread ? "goal" : "treat"; }

// "R,C R,C ..." -> fields: guide, scouts, then the items still in play
// (fewer items than the spec's means some were eaten: the tail is zero-filled).
Fields parse_state(const std::string& text, const WorldSpec& spec) {
  Fields fields(static_cast<size_t>(spec.field_count()), 0);
  std::istringstream in(text);
  std::string cell;
  int n = 0;
  const int max_cells = 1 + spec.scouts + spec.items;
  while (in >> cell) {
    ++n;
    if (n > max_cells)
      throw cli::UsageError("--state: more than " + std::to_string(max_cells) + " cells (guide, " +
                            std::to_string(spec.scouts) + " scouts, " + std::to_string(spec.items) + " " +
                            item_label(spec) + "s)");
    const auto comma = cell.find(',');
    if (comma == std::string::npos)
      throw cli::UsageError("--state: cell " + std::to_string(n) + " '" + cell + "' is not ROW,COL");
    const std::string what = "--state: cell " + std::to_string(n);
    const long row = cli::parse_integer(cell.substr(0, comma), what + " row", 0, spec.grid - 1);
    const long col = cli::parse_integer(cell.substr(comma + 1), what + " column", 0, spec.grid - 1);
    fields[static_cast<size_t>(2 * (n - 1))] = static_cast<uint8_t>(row);
    fields[static_cast<size_t>(2 * (n - 1) + 1)] = static_cast<uint8_t>(col);
  }
  if (n < 1 + spec.scouts)
    throw cli::UsageError("--state: " + std::to_string(n) + " cells given; the guide and " +
                          std::to_string(spec.scouts) + " scouts need " + std::to_string(1 + spec.scouts));
  return fields;
}

std::string byte_bits(const BitFrame& f, int byte) {
  std::string s = f.to_string().substr(static_cast<size_t>(8 * byte), 8);
  return s;
}

void print_fields(const WorldSpec& spec, const FrameLayout& layout, const BitFrame& frame, const Message& m) {
  auto line = [&](const std::string& label, const std::string& value, int first_byte, int bytes) {
    std::string bits;
    for (int b = 0; b < bytes; ++b) bits += (b ? " " : "") + byte_bits(frame, first_byte + b);
    std::printf("  %-9s %-8s bits %3d-%-3d  %s\n", label.c_str(), value.c_str(), 8 * first_byte,
                8 * (first_byte + bytes) - 1, bits.c_str());
  };
  auto cell = [&](int field) {
    return "(" + std::to_string(m.fields[static_cast<size_t>(field)]) + "," +
           std::to_string(m.fields[static_cast<size_t>(field + 1)]) + ")";
  };
  line("guide", cell(WorldSpec::guide_field()), WorldSpec::guide_field(), 2);
  for (int i = 0; i < spec.scouts; ++i)
    line("scout " + std::to_string(i + 1), cell(WorldSpec::scout_field(i)), WorldSpec::scout_field(i), 2);
  for (int j = 0; j < spec.items; ++j)
    line(item_label(spec) + " " + std::to_string(j + 1), cell(spec.item_field(j)), spec.item_field(j), 2);
  line("reward", std::to_string(m.reward), layout.fields, 1);
  if (layout.check != Check::None) line(check_name(layout.check), verdict_name(m.verdict), layout.payload_bytes(), 1);
}

int encode(const cli::Args& args) {
  const FrameShape shape = shape_from(args);
  const Fields fields = parse_state(args.required("state"), shape.spec);
  const long reward = args.integer("reward", 0, -128, 127);
  BitFrame frame;
  encode_frame(shape.layout, fields, static_cast<int>(reward), frame);
  std::printf("%s\n", frame.to_string().c_str());
  if (args.flag("explain")) {
    Message m;
    decode_frame(shape.layout, frame, m);
    print_fields(shape.spec, shape.layout, frame, m);
  }
  return 0;
}

int decode(const cli::Args& args) {
  const FrameShape shape = shape_from(args);
  if (args.positionals().size() != 2) throw cli::UsageError("frame decode takes one BITS argument");
  BitFrame frame;
  try {
    frame = BitFrame::parse(args.positionals()[1]);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("BITS: ") + e.what());
  }
  if (frame.size() != shape.layout.frame_bits())
    throw cli::UsageError("BITS: " + std::to_string(frame.size()) + " bits given; a " +
                          scenario_name(shape.spec.scenario) + " frame with " + check_name(shape.layout.check) +
                          " has " + std::to_string(shape.layout.frame_bits()));
  Message m;
  decode_frame(shape.layout, frame, m);
  std::printf("%s %dx%d, %d scouts, %d %ss, %d bits, check %s: %s\n", scenario_name(shape.spec.scenario),
              shape.spec.grid, shape.spec.grid, shape.spec.scouts, shape.spec.items, item_label(shape.spec).c_str(),
              frame.size(), check_name(shape.layout.check), verdict_name(m.verdict));
  print_fields(shape.spec, shape.layout, frame, m);
  return m.verdict == Verdict::Failed ? 1 : 0;
}

}  // namespace

int frame_command(int argc, char** argv, int first) {
  const cli::Args args(argc, argv, first, {"scenario", "grid", "scouts", "items", "check", "state", "reward"},
                       {"explain"});
  const auto& pos = args.positionals();
  if (pos.empty()) throw cli::UsageError("frame needs encode or decode");
  if (pos[0] == "encode") {
    if (pos.size() != 1) throw cli::UsageError("frame encode takes no positional arguments");
    return encode(args);
  }
  if (pos[0] == "decode") return decode(args);
  throw cli::UsageError("unknown frame command '" + pos[0] + "' (encode, decode)");
}

}  // namespace gs
