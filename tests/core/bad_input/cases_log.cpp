// Sensor logs v1 (.jsonl, .jsonl.gz; ../shared/spec/log-format-v1.md) and TUM trajectories.
#include "core/log/log_reader.hpp"
#include "core/log/log_writer.hpp"
#include "core/log/tum_trajectory.hpp"
#include "tests/core/bad_input/bad_input_cases.hpp"

namespace floorcue::test {

namespace fs = std::filesystem;

namespace {

const BadInputReader kLog{"Sensor log v1",
                          "LogReader(path), then next() to the end (core/log/log_reader.hpp)",
                          [](const fs::path& p) {
                            LogReader reader(p);
                            while (reader.next()) {
                            }
                          }};

const BadInputReader kTum{"TUM trajectory", "read_tum(path) (core/log/tum_trajectory.hpp)",
                          [](const fs::path& p) { (void)read_tum(p); }};

constexpr const char* kHeader =
    R"({"type":"header","format":"floorcue-log","version":1,"lidars":[{"id":"front","pose":[0,0,0],)"
    R"("angle_min":-2.35,"angle_max":2.35,"count":3,"range_min":0.05,"range_max":30}],"cameras":[{"id":"cam0",)"
    R"("width":640,"height":480,"fx":600,"fy":600,"cx":320,"cy":240,"pose":[0,0,0]}]})"
    "\n";

// A log: the header line, then `records` (lines, each ending in "\n" unless it should not).
std::function<fs::path(const fs::path&)> log_lines(std::string records) {
  return [records = std::move(records)](const fs::path& dir) {
    const fs::path path = dir / "run.jsonl";
    write_file(path, kHeader + records);
    return path;
  };
}

// The header with the first `from` replaced by `to`.
std::function<fs::path(const fs::path&)> header_with(std::string from, std::string to) {
  return [from = std::move(from), to = std::move(to)](const fs::path& dir) {
    const fs::path path = dir / "run.jsonl";
    write_file(path, replace_once(kHeader, from, to));
    return path;
  };
}

std::function<fs::path(const fs::path&)> tum_text(std::string text) {
  return [text = std::move(text)](const fs::path& dir) {
    const fs::path path = dir / "est.tum";
    write_file(path, text);
    return path;
  };
}

}  // namespace

void add_log_cases(std::vector<BadInputCase>& out) {
  const auto add = [&out](const BadInputReader& r, std::string what, auto make, std::string expected) {
    out.push_back({&r, std::move(what), std::move(make), std::move(expected)});
  };
  add(
      kLog, "missing file", [](const fs::path& dir) { return dir / "none.jsonl"; },
      "<tmp>/none.jsonl: cannot read log: No such file or directory");
  add(
      kLog, "empty file (no header)",
      [](const fs::path& dir) {
        write_file(dir / "run.jsonl", "");
        return dir / "run.jsonl";
      },
      "<tmp>/run.jsonl: empty log: the header (line 1) is missing");
  add(
      kLog, "truncated header line",
      [](const fs::path& dir) {
        write_file(dir / "run.jsonl", std::string(kHeader).substr(0, 60));
        return dir / "run.jsonl";
      },
      "<tmp>/run.jsonl:1:61: invalid JSON: syntax error while parsing object key - invalid string: missing "
      "closing quote; last read: '\"lidars'; expected string literal");
  add(kLog, "truncated last record",
      log_lines("{\"type\":\"odom\",\"t\":0,\"pose\":[0,0,0]}\n{\"type\":\"odom\",\"t\":1,\"po"),
      "<tmp>/run.jsonl:3:25: invalid JSON: syntax error while parsing object key - invalid string: missing "
      "closing quote; last read: '\"po'; expected string literal");
  add(
      kLog, "truncated .jsonl.gz",
      [](const fs::path& dir) {
        LogHeader header;
        const fs::path full = dir / "full.jsonl.gz";
        LogWriter writer(full, header);
        for (int i = 0; i < 2000; ++i) writer.write(OdomRecord{i * 0.01, {i * 0.001, 0.5, 0.25}});
        writer.close();
        const std::string bytes = read_file(full);
        write_file(dir / "run.jsonl.gz", bytes.substr(0, bytes.size() / 2));
        return dir / "run.jsonl.gz";
      },
      "<tmp>/run.jsonl.gz:994: cannot read log: unexpected end of file (truncated or corrupt compressed "
      "file?)");
  add(
      kLog, "first line is not the header",
      [](const fs::path& dir) {
        write_file(dir / "run.jsonl", "{\"type\":\"odom\",\"t\":0,\"pose\":[0,0,0]}\n");
        return dir / "run.jsonl";
      },
      "<tmp>/run.jsonl:1: /type: line 1 must be the header (type \"header\"), not type \"odom\"");
  add(kLog, "wrong format name", header_with("floorcue-log", "rosbag"),
      "<tmp>/run.jsonl:1: /format: field \"format\" must be \"floorcue-log\", not \"rosbag\"");
  add(kLog, "newer version", header_with("\"version\":1", "\"version\":2"),
      "<tmp>/run.jsonl:1: /version: log version 2 is not supported (this reader reads version 1)");
  add(kLog, "version 2^64", header_with("\"version\":1", "\"version\":18446744073709551616"),
      "<tmp>/run.jsonl:1: /version: field \"version\" must be an integer, not number");
  add(kLog, "lidar count negative", header_with("\"count\":3", "\"count\":-3"),
      "<tmp>/run.jsonl:1: /lidars/0/count: field \"count\" is out of range 0..100000000: -3");
  add(kLog, "lidar count 2^64 - 1", header_with("\"count\":3", "\"count\":18446744073709551615"),
      "<tmp>/run.jsonl:1: /lidars/0/count: field \"count\" is out of range 0..100000000: "
      "18446744073709551615");
  add(kLog, "camera width is a string", header_with("\"width\":640", "\"width\":\"640\""),
      "<tmp>/run.jsonl:1: /cameras/0/width: field \"width\" must be an integer, not string");
  add(kLog, "camera fx zero", header_with("\"fx\":600", "\"fx\":0"),
      "<tmp>/run.jsonl:1: /cameras/0/fx: field \"fx\" must be positive");
  add(kLog, "duplicate key in the header", header_with("\"version\":1", "\"version\":1,\"version\":1"),
      "<tmp>/run.jsonl:1: /version: duplicate key \"version\" (a key may appear only once in an object)");
  add(kLog, "duplicate key in a record", log_lines("{\"type\":\"odom\",\"t\":0,\"t\":5,\"pose\":[0,0,0]}\n"),
      "<tmp>/run.jsonl:2: /t: duplicate key \"t\" (a key may appear only once in an object)");
  add(kLog, "wrong type: pose is a string", log_lines("{\"type\":\"odom\",\"t\":0,\"pose\":\"home\"}\n"),
      "<tmp>/run.jsonl:2: /pose: field \"pose\" must be a pose [x, y, yaw] of 3 numbers");
  add(kLog, "missing field t", log_lines("{\"type\":\"odom\",\"pose\":[0,0,0]}\n"),
      "<tmp>/run.jsonl:2: /t: missing required field \"t\"");
  add(kLog, "huge number t = 1e400", log_lines("{\"type\":\"odom\",\"t\":1e400,\"pose\":[0,0,0]}\n"),
      "<tmp>/run.jsonl:2:20: invalid JSON: number 1e400 is out of range (a double holds at most about "
      "1.8e308)");
  add(kLog, "NaN (not JSON)", log_lines("{\"type\":\"odom\",\"t\":NaN,\"pose\":[0,0,0]}\n"),
      "<tmp>/run.jsonl:2:20: invalid JSON: syntax error while parsing value - invalid literal; last read: "
      "'\"t\":N'");
  add(kLog, "huge number in a pose", log_lines("{\"type\":\"odom\",\"t\":0,\"pose\":[0,-1e999,0]}\n"),
      "<tmp>/run.jsonl:2:32: invalid JSON: number -1e999 is out of range (a double holds at most about "
      "1.8e308)");
  add(kLog, "scan of the wrong length",
      log_lines("{\"type\":\"scan\",\"t\":0,\"lidar\":\"front\",\"ranges\":[1,2]}\n"),
      "<tmp>/run.jsonl:2: /ranges: field \"ranges\" must be an array of 3 entries (lidar \"front\" count), "
      "not 2");
  add(kLog, "scan range is a string",
      log_lines("{\"type\":\"scan\",\"t\":0,\"lidar\":\"front\",\"ranges\":[1,\"far\",2]}\n"),
      "<tmp>/run.jsonl:2: /ranges/1: a range must be a number or null, not string");
  add(kLog, "unknown lidar id",
      log_lines("{\"type\":\"scan\",\"t\":0,\"lidar\":\"rear\",\"ranges\":[1,2,3]}\n"),
      "<tmp>/run.jsonl:2: /lidar: unknown lidar \"rear\" (not in the header)");
  add(kLog, "bbox with 3 numbers",
      log_lines("{\"type\":\"detections\",\"t\":0,\"camera\":\"cam0\",\"objects\":[{\"class\":\"door\","
                "\"confidence\":0.9,\"bbox\":[1,2,3]}]}\n"),
      "<tmp>/run.jsonl:2: /objects/0/bbox: field \"bbox\" must be [u_min, v_min, u_max, v_max] of 4 numbers");
  add(kLog, "timestamps go backwards",
      log_lines(
          "{\"type\":\"odom\",\"t\":5,\"pose\":[0,0,0]}\n{\"type\":\"odom\",\"t\":4,\"pose\":[0,0,0]}\n"),
      "<tmp>/run.jsonl:3: /t: timestamps go backwards: t = 4.000000 after t = 5.000000 on line 2");
  add(kLog, "non-UTF-8 byte in a class name",
      log_lines("{\"type\":\"detections\",\"t\":0,\"camera\":\"cam0\",\"objects\":[{\"class\":"
                "\"do\xc3\x28r\",\"confidence\":0.9,\"bbox\":[1,2,3,4]}]}\n"),
      "<tmp>/run.jsonl:2:68: invalid JSON: syntax error while parsing value - invalid string: ill-formed "
      "UTF-8 byte; last read: '\"do\xc3('");
  add(kLog, "NUL byte inside a line",
      log_lines(std::string("{\"type\":\"odom\",\"t\":0,\0\"pose\":[0,0,0]}\n", 38)),
      "<tmp>/run.jsonl:2:22: invalid JSON: syntax error while parsing object key - unexpected end of input; "
      "expected string literal");
  add(kLog, "a record that is an array", log_lines("[1,2,3]\n"),
      "<tmp>/run.jsonl:2: a record must be a JSON object, not array");
  add(kLog, "deeply nested record (100000 levels)",
      log_lines("{\"type\":\"odom\",\"x\":" + std::string(100000, '[') + std::string(100000, ']') + "}\n"),
      "<tmp>/run.jsonl:2: /t: missing required field \"t\"");
  add(
      kLog, "a 2 GiB line (sparse file, read up to the 64 MiB limit only)",
      [](const fs::path& dir) {
        const fs::path path = dir / "run.jsonl";
        write_file(path, std::string(kHeader) + "{\"type\":\"odom\",\"t\":0,\"notes\":\"");
        fs::resize_file(path, uintmax_t{2} << 30);  // a hole: no disk, no memory
        return path;
      },
      "<tmp>/run.jsonl:2: line longer than 64 MiB, the longest the log reader accepts (a record is one JSON "
      "object of a few kB)");

  add(
      kTum, "missing file", [](const fs::path& dir) { return dir / "none.tum"; },
      "<tmp>/none.tum: cannot open trajectory");
  add(
      kTum, "a folder", [](const fs::path& dir) { return dir; },
      "<tmp>: is a folder, expected a trajectory file");
  add(kTum, "truncated line (5 of 8 numbers)", tum_text("0.0 1 2 0 0 0 0 1\n0.1 1 2 0 0"),
      "<tmp>/est.tum:2: 5 of 8 fields: expected `t x y z qx qy qz qw` separated by spaces");
  add(kTum, "9 numbers on a line", tum_text("0.0 1 2 0 0 0 0 1 7\n"),
      "<tmp>/est.tum:1: more than 8 fields: expected `t x y z qx qy qz qw` separated by spaces");
  add(kTum, "a word instead of a number", tum_text("0.0 1 y 0 0 0 0 1\n"),
      "<tmp>/est.tum:1: field 3 (y): expected a number, got \"y\"");
  add(kTum, "comma separated", tum_text("0.0,1,2,0,0,0,0,1\n"),
      "<tmp>/est.tum:1: field 1 (t): expected a number, got \"0.0,1,2,0,0,0,0,1\"");
  add(kTum, "huge number 1e400", tum_text("0.0 1e400 2 0 0 0 0 1\n"),
      "<tmp>/est.tum:1: field 2 (x): expected a finite number, got \"1e400\"");
  add(kTum, "nan", tum_text("0.0 nan 2 0 0 0 0 1\n"),
      "<tmp>/est.tum:1: field 2 (x): expected a finite number, got \"nan\"");
  add(kTum, "inf timestamp", tum_text("inf 1 2 0 0 0 0 1\n"),
      "<tmp>/est.tum:1: field 1 (t): expected a finite number, got \"inf\"");
  add(kTum, "zero quaternion", tum_text("0.0 1 2 0 0 0 0 0\n"),
      "<tmp>/est.tum:1: the quaternion qx qy qz qw is 0 0 0 0, not a rotation");
  add(kTum, "timestamps go backwards", tum_text("1.0 1 2 0 0 0 0 1\n0.5 1 2 0 0 0 0 1\n"),
      "<tmp>/est.tum:2: timestamps go backwards: t = 0.500000 after t = 1.000000 on line 1");
  add(kTum, "non-UTF-8 bytes", tum_text("0.0 1 2 0 0 0 0 1\n\xff\xfe 1 2 0 0 0 0 1\n"),
      "<tmp>/est.tum:2: field 1 (t): expected a number, got \"\xff\xfe\"");
  add(kTum, "a number with trailing garbage", tum_text("0.0 1 2m 0 0 0 0 1\n"),
      "<tmp>/est.tum:1: field 3 (y): expected a number, got \"2m\"");
}

}  // namespace floorcue::test
