#include "record/csv_sample_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

namespace capek {
namespace {

// Appends `v` in shortest round-trip form; to_chars ignores the locale, so '.' always.
char* put(char* p, char* end, double v) {
  const auto r = std::to_chars(p, end, v);
  return r.ptr;
}
char* put(char* p, char* end, unsigned v) {
  const auto r = std::to_chars(p, end, v);
  return r.ptr;
}
template <class Vec>
char* put_all(char* p, char* end, const Vec& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    *p++ = ',';
    p = put(p, end, v[i]);
  }
  return p;
}

void add_indexed(std::vector<std::string>& names, const char* prefix, const char* unit) {
  for (int i = 1; i <= kJoints; ++i) names.push_back(prefix + std::to_string(i) + unit);
}

}  // namespace

CsvSampleWriter::CsvSampleWriter(std::FILE* file, bool controller_columns, std::size_t buffer_bytes)
    : file_(file), controller_columns_(controller_columns) {
  if (file_ == nullptr) fail(Phrase(CAPEK_PHRASE("recorder", "no output stream")), 0);
  init(buffer_bytes);
}

CsvSampleWriter::CsvSampleWriter(const std::string& path, bool controller_columns, std::size_t buffer_bytes)
    : controller_columns_(controller_columns), path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    fail(Phrase(CAPEK_PHRASE("recorder", "cannot create")), errno);
  } else {
    owns_file_ = true;
    // Our block buffer is the only one: each drain is then a single write(2) of whole
    // lines, rather than stdio splitting a block at its own 4 KiB boundary mid-row.
    std::setvbuf(file_, nullptr, _IONBF, 0);
  }
  init(buffer_bytes);
}

CsvSampleWriter::~CsvSampleWriter() {
  close();
}

void CsvSampleWriter::init(std::size_t buffer_bytes) {
  capacity_ = std::max(buffer_bytes, kMaxRowBytes);
  buffer_.reserve(capacity_);
}

// Once per file, with the first row (or at close() without one): its one allocation is not per row.
bool CsvSampleWriter::write_header(bool contact_column) {
  header_pending_ = false;
  contact_column_ = contact_column;
  std::string line;
  for (const std::string& name : header(controller_columns_, contact_column_)) {
    if (!line.empty()) line += ',';
    line += name;
  }
  line += '\n';
  return ok() && append_line(line.data(), line.data() + line.size());
}

std::vector<std::string> CsvSampleWriter::header(bool controller_columns, bool contact_column) {
  std::vector<std::string> n;
  n.reserve(64);
  n.push_back("t_s");
  add_indexed(n, "q", "_rad");
  add_indexed(n, "qc", "_rad");
  add_indexed(n, "tau_m", "_nm");
  add_indexed(n, "tau_c", "_nm");
  add_indexed(n, "tau_ext", "_nm");
  for (const char* c : {"fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm", "px_m", "py_m", "pz_m"}) n.push_back(c);
  for (const char* c : {"brush_on", "estop", "fault"}) n.push_back(c);
  if (controller_columns) {
    for (const char* c : {"fcx_n", "fcy_n", "fcz_n", "mcx_nm", "mcy_nm", "mcz_nm", "xdx_m", "xdy_m", "xdz_m",
                          "xdrx_rad", "xdry_rad", "xdrz_rad", "rx_m", "ry_m", "rz_m"}) {
      n.push_back(c);
    }
  }
  if (contact_column) n.push_back("contact_n");
  return n;
}

bool CsvSampleWriter::write(const Sample& s) {
  if (!ok()) return false;
  if (closed_) {
    fail(Phrase(CAPEK_PHRASE("recorder", "write after close")), 0);
    return false;
  }
  if (header_pending_ && !write_header(std::isfinite(s.contact_n))) return false;
  char* const begin = row_.data();
  char* const end = begin + row_.size();
  char* p = put(begin, end, s.t_s);
  p = put_all(p, end, s.q_rad);
  p = put_all(p, end, s.qc_rad);
  p = put_all(p, end, s.tau_m_nm);
  p = put_all(p, end, s.tau_c_nm);
  p = put_all(p, end, s.tau_ext_nm);
  p = put_all(p, end, s.wrench_raw);
  p = put_all(p, end, s.flange_p_m);
  *p++ = ',';
  *p++ = s.brush_on ? '1' : '0';
  *p++ = ',';
  *p++ = s.estop ? '1' : '0';
  *p++ = ',';
  p = put(p, end, unsigned{s.fault});
  if (controller_columns_) {
    p = put_all(p, end, s.wrench_ctrl);
    p = put_all(p, end, s.deflection);
    p = put_all(p, end, s.reference_p_m);
  }
  if (contact_column_) {
    *p++ = ',';
    p = put(p, end, s.contact_n);
  }
  *p++ = '\n';
  if (!append_line(begin, p)) return false;
  ++rows_written_;
  ++rows_in_buffer_;
  return true;
}

bool CsvSampleWriter::append_line(const char* begin, const char* end) {
  const auto n = static_cast<std::size_t>(end - begin);
  if (buffer_.size() + n > capacity_ && !drain()) return false;
  buffer_.append(begin, n);  // within the reserved capacity: no allocation
  return true;
}

bool CsvSampleWriter::drain() {
  if (!ok()) return false;
  if (buffer_.empty()) return true;
  errno = 0;
  const std::size_t n = std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
  if (n != buffer_.size()) {
    fail(Phrase(CAPEK_PHRASE("recorder", "write failed")), errno);
    return false;
  }
  buffer_.clear();  // keeps the capacity
  rows_flushed_ += rows_in_buffer_;
  rows_in_buffer_ = 0;
  return true;
}

bool CsvSampleWriter::flush() {
  if (closed_) return ok();
  if (!drain()) return false;
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_)) {
    fail(Phrase(CAPEK_PHRASE("recorder", "flush failed")), errno);
    return false;
  }
  return true;
}

bool CsvSampleWriter::close() {
  if (closed_) return ok();
  if (header_pending_ && file_ != nullptr) write_header(false);
  if (file_ != nullptr) flush();
  closed_ = true;
  if (owns_file_ && file_ != nullptr) {
    errno = 0;
    if (std::fclose(file_) != 0) fail(Phrase(CAPEK_PHRASE("recorder", "close failed")), errno);
  }
  file_ = nullptr;
  return ok();
}

// What failed, the path and the system's text verbatim.
void CsvSampleWriter::fail(const Phrase& what, int errnum) {
  if (!error_.empty()) return;  // the first error is the one that explains the rest
  if (path_.empty())
    error_ = errnum == 0 ? what : Phrase(CAPEK_PHRASE("recorder", "%1: %2"), {what, std::strerror(errnum)});
  else
    error_ = errnum == 0 ? Phrase(CAPEK_PHRASE("recorder", "%1 '%2'"), {what, path_})
                         : Phrase(CAPEK_PHRASE("recorder", "%1 '%2': %3"), {what, path_, std::strerror(errnum)});
}

}  // namespace capek
