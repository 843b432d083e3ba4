#include <gtest/gtest.h>

#include <locale>

#include <bit>
#include <chrono>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "record/csv_reader.hpp"
#include "record/csv_sample_writer.hpp"
#include "record/meta_json.hpp"
#include "record/sample.hpp"
#include "util/json.hpp"
#include "util/text_file.hpp"
#include "temp_dir.hpp"

namespace capek {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
using test::TempDir;

// The spec's columns (shared/docs/sample-format.md), written out rather than generated so
// that the test checks the writer against the document, not against itself.
const std::vector<std::string> kBaseColumns = {
    "t_s",         "q1_rad",      "q2_rad",      "q3_rad",      "q4_rad",      "q5_rad",      "q6_rad",
    "q7_rad",      "qc1_rad",     "qc2_rad",     "qc3_rad",     "qc4_rad",     "qc5_rad",     "qc6_rad",
    "qc7_rad",     "tau_m1_nm",   "tau_m2_nm",   "tau_m3_nm",   "tau_m4_nm",   "tau_m5_nm",   "tau_m6_nm",
    "tau_m7_nm",   "tau_c1_nm",   "tau_c2_nm",   "tau_c3_nm",   "tau_c4_nm",   "tau_c5_nm",   "tau_c6_nm",
    "tau_c7_nm",   "tau_ext1_nm", "tau_ext2_nm", "tau_ext3_nm", "tau_ext4_nm", "tau_ext5_nm", "tau_ext6_nm",
    "tau_ext7_nm", "fx_n",        "fy_n",        "fz_n",        "mx_nm",       "my_nm",       "mz_nm",
    "px_m",        "py_m",        "pz_m",        "brush_on",    "estop",       "fault",
};
const std::vector<std::string> kControllerColumns = {
    "fcx_n", "fcy_n",    "fcz_n",    "mcx_nm",   "mcy_nm", "mcz_nm", "xdx_m", "xdy_m",
    "xdz_m", "xdrx_rad", "xdry_rad", "xdrz_rad", "rx_m",   "ry_m",   "rz_m",
};

// Every double of a sample in column order, for comparing a row with what was written.
std::vector<double> doubles_of(const Sample& s, bool controller) {
  std::vector<double> v{s.t_s};
  for (const auto* j : {&s.q_rad, &s.qc_rad, &s.tau_m_nm, &s.tau_c_nm, &s.tau_ext_nm})
    v.insert(v.end(), j->begin(), j->end());
  v.insert(v.end(), s.wrench_raw.begin(), s.wrench_raw.end());
  v.insert(v.end(), s.flange_p_m.begin(), s.flange_p_m.end());
  v.push_back(s.brush_on ? 1 : 0);
  v.push_back(s.estop ? 1 : 0);
  v.push_back(s.fault);
  if (controller) {
    v.insert(v.end(), s.wrench_ctrl.begin(), s.wrench_ctrl.end());
    v.insert(v.end(), s.deflection.begin(), s.deflection.end());
    v.insert(v.end(), s.reference_p_m.begin(), s.reference_p_m.end());
  }
  return v;
}

// Any finite or infinite double, from its bits, denormals included; NaN is left out since
// its payload and sign are not part of the text form.
double random_double(std::mt19937_64& rng) {
  for (;;) {
    const double d = std::bit_cast<double>(rng());
    if (!std::isnan(d)) return d;
  }
}

Sample random_sample(std::mt19937_64& rng) {
  Sample s;
  auto fill = [&](auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = random_double(rng);
  };
  s.t_s = random_double(rng);
  fill(s.q_rad);
  fill(s.qc_rad);
  fill(s.tau_m_nm);
  fill(s.tau_c_nm);
  fill(s.tau_ext_nm);
  fill(s.wrench_raw);
  fill(s.flange_p_m);
  s.brush_on = rng() & 1;
  s.estop = rng() & 1;
  s.fault = static_cast<std::uint16_t>(rng());
  s.has_controller = true;
  fill(s.wrench_ctrl);
  fill(s.deflection);
  fill(s.reference_p_m);
  return s;
}

// A plausible cycle of a 1 kHz recording.
Sample cycle_sample(int i) {
  Sample s;
  s.t_s = i * 1e-3;
  for (int j = 0; j < kJoints; ++j) {
    s.q_rad[j] = 0.1 * j + 1e-4 * i;
    s.qc_rad[j] = s.q_rad[j] + 1e-6;
    s.tau_m_nm[j] = 10.0 - j + 1e-3 * (i % 1000);
    s.tau_c_nm[j] = 10.0 - j;
    s.tau_ext_nm[j] = s.tau_m_nm[j] - s.tau_c_nm[j];
  }
  s.wrench_raw << 1.5, -2.25, 3.0, 0.125, 0.0, -0.5;
  s.flange_p_m << 0.5, 0.0, 0.3 + 1e-7 * i;
  s.brush_on = (i / 100) % 2 == 1;
  s.fault = static_cast<std::uint16_t>(i % 5 == 0 ? 0 : 3);
  return s;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

std::string read_all(const std::string& path) {
  auto text = read_text_file(path);
  return text ? *text : std::string();
}

TEST(CsvSampleWriter, HeaderIsTheSpecsColumnsInOrder) {
  EXPECT_EQ(CsvSampleWriter::header(false), kBaseColumns);
  std::vector<std::string> with_controller = kBaseColumns;
  with_controller.insert(with_controller.end(), kControllerColumns.begin(), kControllerColumns.end());
  EXPECT_EQ(CsvSampleWriter::header(true), with_controller);
}

TEST(CsvSampleWriter, WritesTheHeaderLineAndPlainRows) {
  TempDir dir;
  const std::string path = dir.file("plain.csv");
  Sample s;
  s.t_s = 0.25;
  s.q_rad[0] = -0.0;
  s.tau_m_nm[6] = 0.1 + 0.2;
  s.brush_on = true;
  s.fault = 12;
  {
    CsvSampleWriter w(path, false);
    ASSERT_TRUE(w.ok()) << to_string(w.error());
    ASSERT_TRUE(w.write(s));
    ASSERT_TRUE(w.close()) << to_string(w.error());
    EXPECT_EQ(w.rows_written(), 1u);
    EXPECT_EQ(w.rows_flushed(), 1u);
  }
  const std::string text = read_all(path);
  std::string header;
  for (const auto& c : kBaseColumns) header += (header.empty() ? "" : ",") + c;
  const std::string row =
      "0.25,-0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0.30000000000000004,0,0,0,0,0,0,0,"
      "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1,0,12";
  EXPECT_EQ(text, header + "\n" + row + "\n");
}

// The contact truth (Sample::contact_n): a column only when the first sample has it, so a record
// without it is what it always was.
TEST(CsvSampleWriter, TheFirstSampleDecidesTheContactColumn) {
  std::vector<std::string> with_contact = kBaseColumns;
  with_contact.push_back("contact_n");
  EXPECT_EQ(CsvSampleWriter::header(false, true), with_contact);
  std::vector<std::string> all = kBaseColumns;
  all.insert(all.end(), kControllerColumns.begin(), kControllerColumns.end());
  all.push_back("contact_n");
  EXPECT_EQ(CsvSampleWriter::header(true, true), all);

  TempDir dir;
  auto write = [&](const std::string& name, bool controller, const std::vector<Sample>& rows) {
    const std::string path = dir.file(name);
    CsvSampleWriter w(path, controller, 4096);
    for (const Sample& s : rows) EXPECT_TRUE(w.write(s)) << to_string(w.error());
    EXPECT_TRUE(w.close()) << to_string(w.error());
    return std::make_pair(read_all(path), w.contact_column());
  };
  std::vector<Sample> rows;
  for (int i = 0; i < 300; ++i) rows.push_back(cycle_sample(i));
  const auto [plain, plain_contact] = write("plain.csv", true, rows);
  EXPECT_FALSE(plain_contact);

  // With contact truth: the same text but for a last column, which reads back bit for bit.
  std::vector<Sample> touching = rows;
  for (int i = 0; i < 300; ++i) touching[i].contact_n = i < 100 ? 0.0 : 12.5 + (0.1 + 0.2) * i;
  touching[200].contact_n = std::numeric_limits<double>::quiet_NaN();  // unknown in a row: "nan"
  const auto [text, has_contact] = write("contact.csv", true, touching);
  EXPECT_TRUE(has_contact);
  const CsvTable t = read_csv_text(text, "contact.csv");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.names, CsvSampleWriter::header(true, true));
  ASSERT_EQ(t.rows(), rows.size());
  const std::vector<double>& c = *t.column("contact_n");
  for (int i = 0; i < 300; ++i) {
    if (i == 200)
      EXPECT_TRUE(std::isnan(c[i]));
    else
      EXPECT_TRUE(same_bits(c[i], touching[i].contact_n)) << i;
  }
  const CsvTable p = read_csv_text(plain, "plain.csv");
  ASSERT_TRUE(p.ok()) << p.error;
  for (std::size_t k = 0; k < p.names.size(); ++k) EXPECT_EQ(p.columns[k], t.columns[k]) << p.names[k];

  // A first sample without it fixes a file without the column, whatever follows.
  std::vector<Sample> late = rows;
  late[1].contact_n = 3.0;
  EXPECT_EQ(write("late.csv", true, late).first, plain);
  // No sample at all: the header alone, without the column.
  std::string header;
  for (const auto& name : kBaseColumns) header += (header.empty() ? "" : ",") + name;
  EXPECT_EQ(write("empty.csv", false, {}).first, header + "\n");
}

TEST(CsvSampleWriter, AFlushBeforeTheFirstRowLeavesTheHeaderToIt) {
  TempDir dir;
  const std::string path = dir.file("early.csv");
  CsvSampleWriter w(path, false);
  ASSERT_TRUE(w.flush()) << to_string(w.error());
  EXPECT_EQ(read_all(path), "");  // nothing is known about the columns yet
  Sample s = cycle_sample(1);
  s.contact_n = 4.0;
  ASSERT_TRUE(w.write(s));
  ASSERT_TRUE(w.close()) << to_string(w.error());
  const CsvTable t = read_csv_text(read_all(path));
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.names, CsvSampleWriter::header(false, true));
  EXPECT_EQ(t.column("contact_n")->front(), 4.0);
}

TEST(CsvRecord, RoundTripIsBitIdentical) {
  TempDir dir;
  std::mt19937_64 rng(20240501);
  std::vector<Sample> samples;
  Sample special;
  special.t_s = 1e-300;
  special.q_rad << -0.0, 0.1 + 0.2, 5e-324, std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
      std::numeric_limits<double>::min(), std::numeric_limits<double>::infinity();
  special.qc_rad.setConstant(-std::numeric_limits<double>::infinity());
  special.tau_m_nm.setConstant(std::nextafter(1.0, 2.0));
  special.fault = std::numeric_limits<std::uint16_t>::max();
  samples.push_back(special);
  for (int i = 0; i < 2000; ++i) samples.push_back(random_sample(rng));

  for (const bool controller : {false, true}) {
    SCOPED_TRACE(controller ? "with controller columns" : "base columns");
    const std::string path = dir.file(controller ? "ctrl.csv" : "base.csv");
    {
      CsvSampleWriter w(path, controller, 4096);  // a small buffer, so that rows straddle drains
      for (const auto& s : samples) ASSERT_TRUE(w.write(s)) << to_string(w.error());
      ASSERT_TRUE(w.close()) << to_string(w.error());
    }
    const CsvTable t = read_csv_file(path);
    ASSERT_TRUE(t.ok()) << t.error;
    EXPECT_FALSE(t.truncated_last_line);
    EXPECT_EQ(t.names, CsvSampleWriter::header(controller));
    ASSERT_EQ(t.rows(), samples.size());
    std::size_t mismatches = 0;
    for (std::size_t r = 0; r < samples.size(); ++r) {
      const std::vector<double> expected = doubles_of(samples[r], controller);
      ASSERT_EQ(expected.size(), t.columns.size());
      for (std::size_t c = 0; c < expected.size(); ++c) {
        if (!same_bits(expected[c], t.columns[c][r]) && mismatches++ < 10) {
          ADD_FAILURE() << "row " << r << " column " << t.names[c] << ": wrote " << expected[c] << ", read "
                        << t.columns[c][r];
        }
      }
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_TRUE(same_bits(t.column("q1_rad")->front(), -0.0));
    EXPECT_EQ(t.column("t_s")->front(), 1e-300);
    EXPECT_EQ((*t.column("q2_rad"))[0], 0.1 + 0.2);
  }
}

TEST(CsvRecord, NanAndInfinityRoundTrip) {
  Sample s;
  s.q_rad[0] = std::numeric_limits<double>::quiet_NaN();
  s.q_rad[1] = -std::numeric_limits<double>::quiet_NaN();
  s.q_rad[2] = std::numeric_limits<double>::infinity();
  s.q_rad[3] = -std::numeric_limits<double>::infinity();
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  std::string text;
  {
    CsvSampleWriter w(f, false);
    ASSERT_TRUE(w.write(s));
    ASSERT_TRUE(w.close()) << to_string(w.error());
    std::rewind(f);
    char buf[4096];
    text.assign(buf, std::fread(buf, 1, sizeof buf, f));
  }
  std::fclose(f);
  EXPECT_NE(text.find("\n0,nan,-nan,inf,-inf,0,"), std::string::npos) << text;
  const CsvTable t = read_csv_text(text);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_TRUE(std::isnan(t.columns[1][0]));
  EXPECT_TRUE(std::isnan(t.columns[2][0]));
  EXPECT_EQ(t.columns[3][0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.columns[4][0], -std::numeric_limits<double>::infinity());
}

// A decimal comma as a Czech desktop has it, built in so the test needs no installed locale.
struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
};

TEST(CsvRecord, DecimalPointIsADotInAnyLocale) {
  const std::locale old = std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
  const std::string old_c = std::setlocale(LC_ALL, nullptr);
  // A system locale with a decimal comma too, where one is installed (cs_CZ, de_DE).
  if (!std::setlocale(LC_ALL, "cs_CZ.UTF-8")) std::setlocale(LC_ALL, "de_DE.UTF-8");
  TempDir dir;
  const std::string path = dir.file("locale.csv");
  Sample s;
  s.t_s = 0.5;
  {
    CsvSampleWriter w(path, false);
    ASSERT_TRUE(w.write(s));
    ASSERT_TRUE(w.close());
  }
  const CsvTable t = read_csv_file(path);
  std::setlocale(LC_ALL, old_c.c_str());
  std::locale::global(old);
  EXPECT_NE(read_all(path).find("\n0.5,"), std::string::npos);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.column("t_s")->front(), 0.5);
}

TEST(CsvRecord, WritesAndReadsAMillionRows) {
  constexpr int kRows = 1'000'000;
  TempDir dir;
  const std::string path = dir.file("million.csv");
  const auto t0 = std::chrono::steady_clock::now();
  {
    CsvSampleWriter w(path, true, 1 << 20);
    for (int i = 0; i < kRows; ++i) {
      if (!w.write(cycle_sample(i))) FAIL() << "row " << i << ": " << to_string(w.error());
    }
    ASSERT_TRUE(w.close()) << to_string(w.error());
    EXPECT_EQ(w.rows_written(), static_cast<std::uint64_t>(kRows));
    EXPECT_EQ(w.rows_flushed(), static_cast<std::uint64_t>(kRows));
  }
  const auto t1 = std::chrono::steady_clock::now();
  // Every field is parsed and checked, but only three columns are kept: the whole table would
  // be 0.5 GB of doubles, whose page faults alone take seconds on a small VM.
  const CsvTable t = read_csv_file(path, {{"t_s", "fault", "rz_m"}});
  const auto t2 = std::chrono::steady_clock::now();
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_FALSE(t.truncated_last_line);
  EXPECT_EQ(t.names, (std::vector<std::string>{"t_s", "fault", "rz_m"}));
  ASSERT_EQ(t.rows(), static_cast<std::size_t>(kRows));
  ASSERT_EQ(t.column("rz_m")->size(), static_cast<std::size_t>(kRows));
  EXPECT_EQ(t.column("t_s")->back(), (kRows - 1) * 1e-3);
  EXPECT_EQ((*t.column("fault"))[1], 3.0);
  using ms = std::chrono::duration<double, std::milli>;
  RecordProperty("write_ms", static_cast<int>(ms(t1 - t0).count()));
  RecordProperty("read_ms", static_cast<int>(ms(t2 - t1).count()));
  std::printf("[ timing   ] %d rows, %.1f MB: write %.0f ms, read %.0f ms\n", kRows,
              static_cast<double>(fs::file_size(path)) / 1e6, ms(t1 - t0).count(), ms(t2 - t1).count());
}

TEST(CsvSampleWriter, DiskFullIsReportedNotThrown) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  const Sample s = cycle_sample(7);
  {
    CsvSampleWriter w(std::string("/dev/full"), true);
    ASSERT_TRUE(w.ok()) << to_string(w.error());  // opening succeeds, writing cannot
    bool all_written = true;
    for (int i = 0; i < 10'000 && all_written; ++i) all_written = w.write(s);
    EXPECT_FALSE(all_written) << "the buffer drains long before 10^4 rows";
    EXPECT_FALSE(w.flush());
    EXPECT_FALSE(w.error().empty());
    EXPECT_NE(to_string(w.error()).find("/dev/full"), std::string::npos) << to_string(w.error());
    EXPECT_FALSE(w.write(s)) << "the error is latched";
    EXPECT_FALSE(w.close());
  }
  {
    // A stream the caller owns, fully buffered by stdio: the error surfaces at flush().
    std::FILE* f = std::fopen("/dev/full", "wb");
    ASSERT_NE(f, nullptr);
    CsvSampleWriter w(f, false);
    EXPECT_TRUE(w.write(s));
    EXPECT_FALSE(w.flush());
    EXPECT_FALSE(w.error().empty());
    EXPECT_FALSE(w.close());
    std::fclose(f);
  }
}

TEST(CsvSampleWriter, UnopenableFileIsReported) {
  CsvSampleWriter w(std::string("/nonexistent-dir/x.csv"), false);
  EXPECT_FALSE(w.ok());
  EXPECT_NE(to_string(w.error()).find("/nonexistent-dir/x.csv"), std::string::npos) << to_string(w.error());
  EXPECT_FALSE(w.write(Sample{}));
  EXPECT_FALSE(w.flush());
  EXPECT_FALSE(w.close());
}

TEST(CsvSampleWriter, FileOnDiskHoldsOnlyWholeLinesBeforeAnyFlush) {
  // What a crash would leave: whatever reached the file so far, with no flush() or close().
  TempDir dir;
  const std::string path = dir.file("live.csv");
  CsvSampleWriter w(path, true, 4096);
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(w.write(cycle_sample(i)));
  ASSERT_GT(w.rows_flushed(), 0u);
  ASSERT_LT(w.rows_flushed(), w.rows_written());
  const std::string on_disk = read_all(path);
  ASSERT_FALSE(on_disk.empty());
  EXPECT_EQ(on_disk.back(), '\n');
  const CsvTable t = read_csv_text(on_disk);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_FALSE(t.truncated_last_line);
  EXPECT_EQ(t.rows(), w.rows_flushed());
  EXPECT_TRUE(w.close()) << to_string(w.error());
}

TEST(CsvReader, FileCutInsideTheLastRowKeepsTheCompleteRows) {
  TempDir dir;
  const std::string path = dir.file("cut.csv");
  constexpr int kRows = 20;
  {
    CsvSampleWriter w(path, false);
    for (int i = 0; i < kRows; ++i) {
      Sample s = cycle_sample(i);
      s.fault = 7;  // a one-character last field: no cut inside the row can look complete
      ASSERT_TRUE(w.write(s));
    }
    ASSERT_TRUE(w.close());
  }
  const std::string text = read_all(path);
  const std::size_t last_row = text.rfind('\n', text.size() - 2) + 1;
  // Every cut strictly inside the last row, from its first character to just before the '7'.
  for (std::size_t cut = last_row + 1; cut < text.size() - 1; ++cut) {
    const CsvTable t = read_csv_text(std::string_view(text).substr(0, cut), "cut.csv");
    ASSERT_TRUE(t.ok()) << "cut at " << cut << ": " << t.error;
    ASSERT_TRUE(t.truncated_last_line) << "cut at " << cut;
    ASSERT_EQ(t.rows(), static_cast<std::size_t>(kRows - 1)) << "cut at " << cut;
    ASSERT_NE(t.warning.find("cut.csv:" + std::to_string(kRows + 1) + ":"), std::string::npos) << t.warning;
  }
  // Cut right after the last field, before its '\n': a complete row without a final newline.
  const CsvTable whole = read_csv_text(std::string_view(text).substr(0, text.size() - 1));
  ASSERT_TRUE(whole.ok()) << whole.error;
  EXPECT_FALSE(whole.truncated_last_line);
  EXPECT_EQ(whole.rows(), static_cast<std::size_t>(kRows));
  // The same through a file on disk.
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  const std::size_t cut = last_row + (text.size() - last_row) / 2;
  ASSERT_EQ(std::fwrite(text.data(), 1, cut, f), cut);
  std::fclose(f);
  const CsvTable t = read_csv_file(path);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_TRUE(t.truncated_last_line);
  EXPECT_EQ(t.rows(), static_cast<std::size_t>(kRows - 1));
  EXPECT_EQ(t.column("t_s")->back(), (kRows - 2) * 1e-3);
}

TEST(CsvReader, MalformedInputIsReportedWithLineAndColumn) {
  const auto error_of = [](std::string_view text) { return read_csv_text(text, "f.csv").error; };
  EXPECT_EQ(error_of("a,b\n1,2\n3\n"), "f.csv:3:2: 1 fields, the header has 2");
  EXPECT_EQ(error_of("a,b\n1,2,3\n"), "f.csv:2:5: more fields than the header's 2");
  EXPECT_EQ(error_of("a,b\n1,x2\n"), "f.csv:2:3: not a number: 'x2'");
  EXPECT_EQ(error_of("a,b\n1,2.5.1\n"), "f.csv:2:3: not a number: '2.5.1'");
  EXPECT_EQ(error_of("a,b\n1,,\n"), "f.csv:2:3: empty field");
  EXPECT_EQ(error_of("a,b\n1,2\n\n3,4\n"), "f.csv:3:1: blank line");
  EXPECT_EQ(error_of("a,,b\n"), "f.csv:1:3: empty column name");
  EXPECT_EQ(error_of("a,b,a\n"), "f.csv:1:5: duplicate column 'a'");
  EXPECT_EQ(error_of(""), "f.csv:1:1: no header line");
  // An unterminated last line with a bad field before its last one is damage, not a cut.
  EXPECT_EQ(error_of("a,b,c\n1,x,3"), "f.csv:2:3: not a number: 'x'");
  // The rows before an error are kept.
  const CsvTable t = read_csv_text("a,b\n1,2\n3,4\nz,5\n");
  EXPECT_FALSE(t.ok());
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_NE(read_csv_file("/nonexistent-dir/x.csv").error.find("cannot open"), std::string::npos);
}

TEST(CsvReader, ToleratesMissingFinalNewlineCrlfSpacesAndTrailingBlankLines) {
  for (const char* text : {"a,b\n1,2\n3,4", "a,b\r\n1,2\r\n3,4\r\n", "a , b\n 1, 2\n3 ,4\n", "a,b\n1,2\n3,4\n\n\r\n"}) {
    const CsvTable t = read_csv_text(text);
    ASSERT_TRUE(t.ok()) << text << ": " << t.error;
    EXPECT_FALSE(t.truncated_last_line);
    ASSERT_EQ(t.names, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(*t.column("a"), (std::vector<double>{1, 3}));
    EXPECT_EQ(*t.column("b"), (std::vector<double>{2, 4}));
  }
  const CsvTable header_only = read_csv_text("t_s,fault");
  EXPECT_TRUE(header_only.ok());
  EXPECT_EQ(header_only.rows(), 0u);
  EXPECT_EQ(header_only.index_of("fault"), 1);
  EXPECT_EQ(header_only.index_of("nope"), -1);
  EXPECT_EQ(header_only.column("nope"), nullptr);
}

// The file reader streams through a buffer and the text reader does not: both must agree.
CsvTable read_via_file(std::string_view text) {
  const fs::path path =
      fs::temp_directory_path() /
      ("capek_csv_via_file_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return {};
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
  CsvTable t = read_csv_file(path.string());
  fs::remove(path);
  return t;
}

TEST(CsvReader, FileAndTextReadersAgree) {
  for (const char* text : {"a,b\n1,2\n3\n", "a,b\n1,x2\n", "a,b\n1,2\n\n3,4\n", "a,b\n1,2\n3,", "a,b\n1,2\n3,4",
                           "a,b\r\n1,2\r\n", "", "a,b\n1,2\n\n\n"}) {
    SCOPED_TRACE(text);
    const CsvTable from_text = read_csv_text(text, "X");
    const CsvTable from_file = read_via_file(text);
    EXPECT_EQ(from_text.ok(), from_file.ok());
    // The messages differ only in the source's name.
    const auto strip = [](const std::string& m) { return m.empty() ? m : m.substr(m.find(':')); };
    EXPECT_EQ(strip(from_text.error), strip(from_file.error));
    EXPECT_EQ(strip(from_text.warning), strip(from_file.warning));
    EXPECT_EQ(from_text.truncated_last_line, from_file.truncated_last_line);
    EXPECT_EQ(from_text.rows(), from_file.rows());
    EXPECT_EQ(from_text.columns, from_file.columns);
  }
}

TEST(CsvReader, LinesLongerThanTheReadBuffer) {
  // 200k columns: the header and each row exceed the file reader's 1 MiB buffer.
  constexpr int kColumns = 200'000;
  std::string text;
  // Appended piecewise: GCC 12 reports a false -Wrestrict on const char* + std::string here.
  for (int c = 0; c < kColumns; ++c) {
    text += c ? ",c" : "c";
    text += std::to_string(c);
  }
  text += '\n';
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < kColumns; ++c) {
      if (c) text += ',';
      text += std::to_string(1'000'000 * (r + 1) + c);
    }
    text += '\n';
  }
  ASSERT_GT(text.find('\n'), std::size_t{1} << 20);
  ASSERT_GT(text.size() - text.rfind('\n', text.size() - 2), std::size_t{1} << 20);
  const CsvTable t = read_via_file(text);
  ASSERT_TRUE(t.ok()) << t.error;
  ASSERT_EQ(t.names.size(), static_cast<std::size_t>(kColumns));
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(*t.column("c199999"), (std::vector<double>{1'199'999, 2'199'999, 3'199'999}));
}

TEST(CsvReader, OnlyColumnsKeepsTheAskedOnesInFileOrderAndChecksTheRest) {
  const CsvTable t = read_csv_text("a,b,c\n1,2,3\n4,5,6\n", "<text>", {{"c", "a", "missing"}});
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.names, (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(*t.column("c"), (std::vector<double>{3, 6}));
  EXPECT_EQ(t.column("b"), nullptr);
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(read_csv_text("a,b,c\n1,z,3\n", "f", {{"a"}}).error, "f:2:3: not a number: 'z'");
  const CsvTable none = read_csv_text("a,b\n1,2\n4,5\n", "<text>", {{"zz"}});
  EXPECT_TRUE(none.names.empty());
  EXPECT_EQ(none.rows(), 2u);
}

RunMeta example_meta() {
  RunMeta m;
  m.program_version = "0.1.0";
  m.command_line = {"capek", "sim", "--seed", "18446744073709551615", "--out", "a \"b\".csv"};
  m.start_time_utc = iso8601_utc(std::chrono::system_clock::time_point(std::chrono::milliseconds(1700000000123)));
  m.random_seed = 18446744073709551615ull;
  m.period_s = 1e-3;
  m.robot = "iiwa7";
  m.tool = "brush";
  m.controller_mode = "cartesian_compliance";
  m.parameters = {{"stiffness_n_per_m", 500.0}, {"axis", std::string("z")}, {"repeats", 3.0}};
  m.fault_codes = {{0, "none"}, {3, "joint limit"}, {12, "estop"}};
  m.settings = {{"gains", {{"kp", {1, 2, 3}}}}, {"filter_hz", 20}};
  m.extra = {{"experiment", {{"name", "step"}, {"id", 7}}}};
  return m;
}

TEST(MetaJson, ParsesAndHoldsEveryField) {
  const std::string text = meta_json(example_meta());
  std::string why;
  const auto doc = parse_json(text, "meta.json", &why);
  ASSERT_TRUE(doc) << why << "\n" << text;
  const nlohmann::ordered_json& d = *doc;
  EXPECT_EQ(d.at("program"), "capek");
  EXPECT_EQ(d.at("program_version"), "0.1.0");
  ASSERT_EQ(d.at("command_line").size(), 6u);
  EXPECT_EQ(d.at("command_line").at(5), "a \"b\".csv");
  EXPECT_EQ(d.at("start_time_utc"), "2023-11-14T22:13:20.123Z");
  EXPECT_TRUE(d.at("random_seed").is_number_unsigned());
  EXPECT_EQ(d.at("random_seed").get<std::uint64_t>(), 18446744073709551615ull);
  EXPECT_NE(text.find("\"random_seed\":18446744073709551615"), std::string::npos) << "the seed is exact in the text";
  EXPECT_EQ(d.at("period_s").get<double>(), 1e-3);
  EXPECT_EQ(d.at("robot"), "iiwa7");
  EXPECT_EQ(d.at("tool"), "brush");
  EXPECT_EQ(d.at("controller_mode"), "cartesian_compliance");
  EXPECT_EQ(d.at("parameters").at("stiffness_n_per_m").get<double>(), 500.0);
  EXPECT_EQ(d.at("parameters").at("axis"), "z");
  EXPECT_EQ(d.at("parameters").at("repeats").get<double>(), 3.0);
  EXPECT_EQ(d.at("fault_codes").at("0"), "none");
  EXPECT_EQ(d.at("fault_codes").at("3"), "joint limit");
  EXPECT_EQ(d.at("fault_codes").at("12"), "estop");
  EXPECT_EQ(d.at("settings").at("gains").at("kp").at(2).get<double>(), 3.0);
  EXPECT_EQ(d.at("settings").at("filter_hz").get<double>(), 20.0);
  EXPECT_EQ(d.at("experiment").at("name"), "step");
  EXPECT_FALSE(d.contains("meta_warnings"));
  // The members in the order sample-format.md lists them, the caller's extras last; the
  // parameters in the experiment's order.
  std::vector<std::string> keys;
  for (const auto& [k, v] : d.items()) keys.push_back(k);
  const std::vector<std::string> expected = {
      "program", "program_version", "command_line", "start_time_utc", "random_seed", "period_s",  "robot",
      "tool",    "controller_mode", "parameters",   "fault_codes",    "settings",    "experiment"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(d.at("parameters").begin().key(), "stiffness_n_per_m");
  EXPECT_EQ(text.find('\n'), text.size() - 1) << "one line";
}

TEST(MetaJson, RepeatedKeysAreDroppedAndListedAndNonFiniteIsNull) {
  RunMeta m = example_meta();
  m.random_seed.reset();
  m.period_s = std::numeric_limits<double>::quiet_NaN();
  m.settings = nullptr;
  m.extra.push_back({"robot", "shadowed"});
  m.extra.push_back({"meta_warnings", "the caller's"});
  m.parameters.push_back({"axis", std::string("x")});
  const std::string text = meta_json(m);
  std::string why;
  const auto doc = parse_json(text, "meta.json", &why);
  ASSERT_TRUE(doc) << why << "\n" << text;
  EXPECT_TRUE(doc->at("random_seed").is_null());
  EXPECT_TRUE(doc->at("period_s").is_null());  // JSON has no NaN: null, "no value"
  EXPECT_TRUE(doc->at("settings").is_null());
  EXPECT_EQ(doc->at("robot"), "iiwa7");  // the first kept
  EXPECT_EQ(doc->at("parameters").at("axis"), "z");
  ASSERT_EQ(doc->at("meta_warnings").size(), 3u) << text;
  EXPECT_EQ(doc->at("meta_warnings").at(0), "duplicate parameter 'axis' dropped");
  EXPECT_EQ(doc->at("meta_warnings").at(1), "duplicate member 'robot' dropped");
  EXPECT_EQ(doc->at("meta_warnings").at(2), "duplicate member 'meta_warnings' dropped");
  EXPECT_EQ(meta_json(RunMeta{}).back(), '\n');
  EXPECT_TRUE(parse_json(meta_json(RunMeta{}), "empty meta"));
}

TEST(MetaJson, Iso8601Utc) {
  using std::chrono::system_clock;
  EXPECT_EQ(iso8601_utc(system_clock::time_point{}), "1970-01-01T00:00:00.000Z");
  EXPECT_EQ(iso8601_utc(system_clock::time_point(std::chrono::milliseconds(951782400999))), "2000-02-29T00:00:00.999Z");
}

TEST(MetaJson, AtomicWriteReplacesTheFileAndLeavesNoTmp) {
  TempDir dir;
  const std::string path = dir.file("meta.json");
  std::string error;
  ASSERT_TRUE(write_text_file_atomically(path, "old\n", &error)) << error;
  const std::string text = meta_json(example_meta());
  ASSERT_TRUE(write_text_file_atomically(path, text, &error)) << error;
  EXPECT_EQ(read_all(path), text);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1u);

  const std::string bad = dir.file("no-such-dir/meta.json");
  EXPECT_FALSE(write_text_file_atomically(bad, text, &error));
  EXPECT_NE(error.find("no-such-dir"), std::string::npos) << error;
  EXPECT_FALSE(write_text_file_atomically(bad, text, nullptr));
  EXPECT_FALSE(fs::exists(bad + ".tmp"));
}

}  // namespace
}  // namespace capek
