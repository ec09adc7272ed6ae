// HDF5 files held in memory (file images), so that the same code reads and
// writes files and pipes (doc/design.md 3). Read errors name the source.
#pragma once
#include <hdf5.h>

#include <memory>
#include <functional>
#include <string>
#include <vector>

namespace gr {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class H5Id {
 public:
  H5Id() = default;
  H5Id(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  H5Id(H5Id&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  H5Id& operator=(H5Id&& o) noexcept;
  ~H5Id();
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*closer_)(hid_t) = nullptr;
};

class H5File {
 public:
  H5File() = default;
  H5File(H5File&& o) noexcept;
  H5File& operator=(H5File&&) = delete;
  ~H5File();
  // An empty file in memory, for writing.
  static H5File create();
  // Opens a file image read-only; source names it in errors.
  static H5File open_image(const std::string& bytes, const std::string& source);
  // Reads a whole file ("-": standard input) and opens it.
  static H5File read(const std::string& path);
  // The root's 'format' attribute; data_error when there is none.
  std::string format() const;
  // Closes a file made by create() and returns its bytes, ready to be
  // written out; the file cannot be used after.
  std::string image();
  hid_t id() const { return file_.get(); }
  const std::string& source() const { return source_; }

 private:
  H5Id file_;
  std::string source_;
  struct WrittenBytes;
  std::unique_ptr<WrittenBytes> written_;  // of a file being written: its bytes once closed
};

// Reading and writing inside a file or group; every read throws data_error
// naming source and path when the object is missing or has the wrong shape.
//
// Units: a dataset carries its unit in a text attribute "units", a physical
// attribute NAME in a text attribute NAME_units beside it (HDF5 attributes
// have no attributes). The writers that take a unit give it with the name,
// so each is defined once, where the name is. Units are written as in the
// tables (a0, t0, m0, f0, rad, 1; products with '.', powers with '^').
namespace h5 {

// How a dataset's one chunk is stored: always under a Fletcher32 checksum,
// with Compression::deflate compressed first (bytes shuffled, then zlib
// level 6). Either way the same data give the same bytes.
enum class Compression { none, deflate };

bool exists(hid_t loc, const std::string& path);
// A group; links: how many it will hold, when many (its header sized for them).
H5Id create_group(hid_t loc, const std::string& name, size_t links = 0);
H5Id open_group(hid_t loc, const std::string& name, const std::string& source);
// Each object that group links to, in the order of the links' names, opened
// by its address: a group keeps its links in its header (keep_compact, in
// h5file.cpp), where opening by name looks through all of them, so that a
// loop opening each by name costs as the square of their number.
void for_each_member(hid_t group, const std::string& source,
                     const std::function<void(const std::string& name, hid_t object)>& visit);

// rows x cols doubles, row-major; cols == 0 writes a 1-D dataset of rows;
// with its "units" attribute.
void write_doubles(hid_t loc, const std::string& name, const double* data, size_t rows, size_t cols,
                   const std::string& units, Compression compression = Compression::none);
// Without a unit (the dataset then has no "units" attribute).
void write_doubles(hid_t loc, const std::string& name, const double* data, size_t rows, size_t cols);
// A 1-D dataset of 64-bit integers (indices, for readers that want integers).
void write_longs(hid_t loc, const std::string& name, const long* data, size_t rows);
// rows x cols of them (cols == 0: 1-D) with a "units" attribute, and back.
void write_longs(hid_t loc, const std::string& name, const long* data, size_t rows, size_t cols,
                 const std::string& units, Compression compression = Compression::none);
std::vector<long> read_longs(hid_t loc, const std::string& name, size_t rows, size_t cols, const std::string& source);
// Reads a dataset, which must be 1-D of length rows (cols == 0) or rows x cols.
std::vector<double> read_doubles(hid_t loc, const std::string& name, size_t rows, size_t cols,
                                 const std::string& source);
// Two columns of equal length as one n x 2 dataset, and back.
void write_pairs(hid_t loc, const std::string& name, const std::vector<double>& a, const std::vector<double>& b,
                 const std::string& units, Compression compression = Compression::none);
void write_pairs(hid_t loc, const std::string& name, const std::vector<double>& a, const std::vector<double>& b);
void read_pairs(hid_t loc, const std::string& name, size_t rows, const std::string& source, std::vector<double>& a,
                std::vector<double>& b);
// The first dimension of a dataset.
size_t length(hid_t loc, const std::string& name, const std::string& source);

// A physical quantity, with its unit in NAME_units.
void write_attr(hid_t loc, const std::string& name, double value, const std::string& units);
void write_attr(hid_t loc, const std::string& name, const std::vector<double>& values, const std::string& units);
// Without a unit.
void write_attr(hid_t loc, const std::string& name, double value);
void write_attr(hid_t loc, const std::string& name, const std::vector<double>& values);
// Text, as a variable-length UTF-8 string (h5py reads it as str).
void write_attr(hid_t loc, const std::string& name, const std::string& value);
// A count, as a 64-bit integer.
void write_count(hid_t loc, const std::string& name, long value);
// A count in lo .. hi (stored as an integer, or as a double by older layouts).
long read_count(hid_t loc, const std::string& name, long lo, long hi, const std::string& source);
double read_attr_double(hid_t loc, const std::string& name, const std::string& source);
std::vector<double> read_attr_doubles(hid_t loc, const std::string& name, size_t count,
                                      const std::string& source);
std::string read_attr_string(hid_t loc, const std::string& name, const std::string& source);
bool has_attr(hid_t loc, const std::string& name);
// Checks the 'format' and 'format_version' attributes of a location; the
// version must lie in oldest .. newest, and is returned.
int check_layout(hid_t loc, const std::string& format, int oldest, int newest, const std::string& source);
// Every dataset at or below loc that holds data is stored in chunks under
// a Fletcher32 checksum, as the writers store them (write_doubles), so that
// the library checks its bytes on read: data_error naming source and the
// dataset otherwise (a dataset rewritten by another program without one).
void require_checksums(hid_t loc, const std::string& source);
// A list of lines as one text attribute, newline-terminated.
void write_lines(hid_t loc, const std::string& name, const std::vector<std::string>& lines);
std::vector<std::string> read_lines(hid_t loc, const std::string& name, const std::string& source);

}  // namespace h5
}  // namespace gr
