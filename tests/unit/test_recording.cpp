// The replay's reading path (issue 16): the compact store, the CSV cut, meta.json read back, and
// the writer's shortest round-trip numbers.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "record/csv_cut.hpp"
#include "record/csv_reader.hpp"
#include "record/csv_sample_writer.hpp"
#include "record/meta_json.hpp"
#include "record/recording.hpp"
#include "record/run_meta_reader.hpp"
#include "temp_dir.hpp"

namespace capek {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CsvSampleWriter, NumbersAreInTheShortestFormThatReadsBack) {
  TempDir dir;
  const std::string path = dir.file("s.csv");
  Sample s;
  s.t_s = 0.1 + 0.2;  // 0.30000000000000004: the shortest form that reads back needs every digit
  s.q_rad[0] = 172.38;
  s.q_rad[1] = 172.38 + 1e-13;
  s.tau_ext_nm[0] = 1e-300;
  {
    CsvSampleWriter w(path, false);
    ASSERT_TRUE(w.write(s));
    ASSERT_TRUE(w.close());
  }
  const std::string text = read_text(path);
  const std::string row = text.substr(text.find('\n') + 1);
  EXPECT_EQ(row.rfind("0.30000000000000004,172.38,172.3800000000001,", 0), 0u) << row;
  EXPECT_NE(row.find(",1e-300,"), std::string::npos) << row;
  const CsvTable t = read_csv_file(path);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ((*t.column("t_s"))[0], s.t_s);
  EXPECT_EQ((*t.column("q1_rad"))[0], 172.38);
  EXPECT_EQ((*t.column("q2_rad"))[0], s.q_rad[1]);
  EXPECT_EQ((*t.column("tau_ext1_nm"))[0], 1e-300);
}

TEST(Recording, KeepsTheTimeAsDoublesAndTheDrawnColumnsAsFloats) {
  TempDir dir;
  write_text(dir.file("a.csv"), "t_s,q1_rad,tau_m1_nm,fault\n0,0.5,9,0\n3600.001,0.25,9,3\n");
  const Recording r = load_recording(dir.file("a.csv"));
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.rows(), 2u);
  EXPECT_EQ(r.t_s[1], 3600.001);
  EXPECT_EQ(r.file_columns, (std::vector<std::string>{"t_s", "q1_rad", "tau_m1_nm", "fault"}));
  EXPECT_EQ(r.column("tau_m1_nm"), nullptr);  // not drawn: not kept
  ASSERT_NE(r.column("q1_rad"), nullptr);
  EXPECT_EQ((*r.column("fault"))[1], 3.0f);
  EXPECT_EQ(r.row_at(-1), 0u);
  EXPECT_EQ(r.row_at(3600), 0u);
  EXPECT_EQ(r.row_at(3600.001), 1u);
}

TEST(Recording, ACutOffOrMalformedFileKeepsTheRowsBeforeItsLine) {
  TempDir dir;
  write_text(dir.file("cut.csv"), "t_s,q1_rad\n0,1\n0.001,2\n0.002,3\n0.0");
  const Recording cut = load_recording(dir.file("cut.csv"));
  EXPECT_TRUE(cut.error.empty());
  EXPECT_EQ(cut.rows(), 3u);
  EXPECT_NE(cut.warning.find("cut.csv:5:"), std::string::npos) << cut.warning;

  write_text(dir.file("bad.csv"), "t_s,q1_rad\n0,1\n0.001,2\n0.002,zz\n0.003,4\n");
  const Recording bad = load_recording(dir.file("bad.csv"));
  EXPECT_EQ(bad.rows(), 2u);
  EXPECT_NE(bad.error.find("bad.csv:4:7: not a number: 'zz'"), std::string::npos) << bad.error;

  write_text(dir.file("back.csv"), "q1_rad,t_s\n1,0\n2,0.5\n3,0.25\n");
  const Recording back = load_recording(dir.file("back.csv"));
  EXPECT_EQ(back.rows(), 2u);
  EXPECT_NE(back.error.find("back.csv:4:3: t_s goes back in time"), std::string::npos) << back.error;
}

TEST(Recording, ForeignAndBrokenFilesAreRefusedWithTheirLineAndColumn) {
  TempDir dir;
  struct Case {
    std::string name, text, expected;
  } cases[] = {
      {"empty.csv", "", "empty.csv:1:1: no header line"},
      {"foreign.csv", "date,price\n2024-01-02,3\n", "foreign.csv:1:1: no t_s column"},
      {"binary.csv", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), "binary.csv:"},
      {"header_only.csv", "t_s,q1_rad\n", ""},
  };
  for (const Case& c : cases) {
    write_text(dir.file(c.name), c.text);
    const Recording r = load_recording(dir.file(c.name));
    EXPECT_EQ(r.rows(), 0u) << c.name;
    if (c.expected.empty())
      EXPECT_TRUE(r.error.empty()) << c.name << ": " << r.error;
    else
      EXPECT_NE(r.error.find(c.expected), std::string::npos) << c.name << ": " << r.error;
  }
  const Recording none = load_recording(dir.file("nowhere.csv"));
  EXPECT_NE(none.error.find("cannot open"), std::string::npos);
}

TEST(Recording, ProgressReachesTheEndAndCanCancel) {
  TempDir dir;
  std::string text = "t_s,q1_rad\n";
  for (int i = 0; i < 200000; ++i) text += std::to_string(i * 1e-3) + ",0.123456789\n";  // > 2 MiB
  write_text(dir.file("long.csv"), text);
  double last = 0;
  RecordingLoadOptions o;
  o.progress = [&](double f) {
    EXPECT_GE(f, last);
    last = f;
    return true;
  };
  EXPECT_EQ(load_recording(dir.file("long.csv"), o).rows(), 200000u);
  EXPECT_DOUBLE_EQ(last, 1.0);
  o.progress = [](double) { return false; };
  const Recording cancelled = load_recording(dir.file("long.csv"), o);
  EXPECT_TRUE(cancelled.cancelled);
  EXPECT_LT(cancelled.rows(), 200000u);
}

// Read in parts, the caller is asked before the parts are parsed, while their lines are counted:
// a replay window closed during that first pass over an hour-long file does not wait for it.
TEST(Recording, ReadInPartsCanCancelWhileCountingLines) {
  TempDir dir;
  std::string text = "t_s,q1_rad\n";
  for (int i = 0; i < 200000; ++i) text += std::to_string(i * 1e-3) + ",0.123456789\n";
  write_text(dir.file("long.csv"), text);
  RecordingLoadOptions o;
  o.parallel_min_bytes = 1 << 20;
  o.threads = 2;
  std::vector<double> asked;
  o.progress = [&](double f) {
    asked.push_back(f);
    return false;
  };
  const Recording r = load_recording(dir.file("long.csv"), o);
  EXPECT_TRUE(r.cancelled);
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_EQ(asked[0], 0.0);
  EXPECT_EQ(r.rows(), 0u);  // nothing parsed
}

// Read in parts (one thread each) or whole: the same rows, the same messages, the same line
// numbers — wherever the fault falls, inside a part or at a join.
TEST(Recording, ReadInPartsIsReadWhole) {
  TempDir dir;
  std::vector<std::string> lines;
  for (int i = 0; i < 400; ++i) lines.push_back(std::to_string(i * 1e-3) + "," + std::to_string(0.5 + i) + ",7");
  auto write = [&](const std::vector<std::string>& body, const std::string& tail) {
    std::string text = "t_s,q1_rad,fault\n";
    for (const auto& l : body) text += l + "\n";
    write_text(dir.file("p.csv"), text + tail);
  };
  auto compare = [&](const std::string& what) {
    RecordingLoadOptions whole;
    whole.parallel_min_bytes = SIZE_MAX;
    const Recording a = load_recording(dir.file("p.csv"), whole);
    for (unsigned threads : {2u, 3u, 4u}) {
      RecordingLoadOptions parts;
      parts.parallel_min_bytes = 0;
      parts.threads = threads;
      const Recording b = load_recording(dir.file("p.csv"), parts);
      EXPECT_EQ(a.error, b.error) << what << ", " << threads << " parts";
      EXPECT_EQ(a.warning, b.warning) << what << ", " << threads << " parts";
      EXPECT_EQ(a.t_s, b.t_s) << what << ", " << threads << " parts";
      EXPECT_EQ(a.names, b.names) << what;
      EXPECT_EQ(a.columns, b.columns) << what << ", " << threads << " parts";
    }
    return a;
  };
  write(lines, "");
  EXPECT_EQ(compare("good").rows(), 400u);
  write(lines, "0.4,1");  // cut off
  EXPECT_FALSE(compare("cut off").warning.empty());
  write(lines, "\n\n");  // blank lines at the end: fine
  EXPECT_TRUE(compare("blank end").error.empty());
  for (const int bad : {1, 99, 100, 101, 199, 200, 250, 399}) {
    auto broken = lines;
    broken[static_cast<std::size_t>(bad)] = "0.5,x,7";
    write(broken, "");
    EXPECT_EQ(compare("bad " + std::to_string(bad)).rows(), static_cast<std::size_t>(bad));
    broken = lines;
    broken[static_cast<std::size_t>(bad)] = "-1,1,7";  // the time goes back
    write(broken, "");
    EXPECT_NE(compare("back " + std::to_string(bad)).error.find("goes back"), std::string::npos) << bad;
    broken = lines;
    broken[static_cast<std::size_t>(bad)] = "";  // a blank line inside
    write(broken, "");
    if (bad != 399) {
      EXPECT_NE(compare("blank " + std::to_string(bad)).error.find("blank line"), std::string::npos) << bad;
    }
  }
}

TEST(CsvCut, CopiesTheHeaderAndExactlyTheRowsInRangeAsTheyAre) {
  TempDir dir;
  write_text(dir.file("a.csv"), "q1_rad, t_s\n1.50,0\n2.000,0.5\n3,1\n4,1.5\n5,2\n");
  std::size_t rows = 0;
  std::string error;
  ASSERT_TRUE(copy_csv_time_range(dir.file("a.csv"), dir.file("cut.csv"), 0.5, 1.5, &rows, &error)) << error;
  EXPECT_EQ(rows, 3u);
  EXPECT_EQ(read_text(dir.file("cut.csv")), "q1_rad, t_s\n2.000,0.5\n3,1\n4,1.5\n");
  write_text(dir.file("f.csv"), "a,b\n1,2\n");
  EXPECT_FALSE(copy_csv_time_range(dir.file("f.csv"), dir.file("x.csv"), 0, 1, &rows, &error));
  EXPECT_NE(error.find("no t_s column"), std::string::npos);
}

TEST(RunMetaReader, ReadsBackWhatMetaJsonWrites) {
  TempDir dir;
  RunMeta m;
  m.program_version = "1.2.3";
  m.start_time_utc = "2026-01-02T03:04:05.006Z";
  m.period_s = 0.001;
  m.robot = "iiwa7";
  m.tool = "brush";
  m.controller_mode = "robust";
  m.random_seed = 42;
  m.parameters = {{"poses", std::string("P1")}, {"amplitude_rad", 0.1}};
  m.fault_codes = {{0, "none"}, {3, "joint limit"}};
  m.settings = nlohmann::ordered_json{{"stiffness_n_per_m", 500}};
  write_text(dir.file("meta.json"), meta_json(m));
  std::string error, warning;
  const auto r = read_run_meta(dir.file("meta.json"), &error, &warning);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->program_version, "1.2.3");
  EXPECT_EQ(r->tool, "brush");
  EXPECT_EQ(r->controller_mode, "robust");
  EXPECT_EQ(r->period_s, 0.001);
  EXPECT_EQ(r->random_seed, 42u);
  ASSERT_EQ(r->parameters.size(), 2u);
  EXPECT_EQ(std::get<double>(r->parameters[1].value), 0.1);
  EXPECT_EQ(r->fault_codes.at(3), "joint limit");
  EXPECT_EQ(r->settings["stiffness_n_per_m"], 500);
  EXPECT_TRUE(warning.empty()) << warning;

  write_text(dir.file("bad.json"), "{\"tool\": \"brush\",\n \"robot\": }\n");
  EXPECT_FALSE(read_run_meta(dir.file("bad.json"), &error));
  EXPECT_NE(error.find("bad.json:2:"), std::string::npos) << error;
  write_text(dir.file("odd.json"), "{\"tool\": 5, \"robot\": \"iiwa7\"}");
  const auto odd = read_run_meta(dir.file("odd.json"), &error, &warning);
  ASSERT_TRUE(odd);
  EXPECT_EQ(odd->robot, "iiwa7");
  EXPECT_NE(warning.find("tool"), std::string::npos);
}

}  // namespace
}  // namespace capek
