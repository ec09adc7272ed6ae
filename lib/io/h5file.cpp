#include "io/h5file.hpp"

#include <hdf5_hl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>

#include "base/byte_stream.hpp"
#include "base/error.hpp"

namespace gr {

namespace {

// The library prints its own error stack by default; our errors say it once.
void silence_hdf5() {
  static bool done = false;
  if (!done) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    done = true;
  }
}

std::string object_name(hid_t loc, const std::string& name) {
  char buf[512] = "";
  // The name may be longer than buf (or, in a damaged file, nonsense): take
  // what the library wrote, which it ends with a NUL.
  const ssize_t n = H5Iget_name(loc, buf, sizeof buf);
  std::string base = n > 0 ? std::string(buf, strnlen(buf, sizeof buf)) : "";
  if (base == "/") base.clear();
  return base + "/" + name;
}

// A group's links and attributes kept in its object header, which carries a
// checksum, never moved to "dense" storage: the library keeps that in
// fractal heaps whose blocks have none, so that a damaged byte there would
// be read as a name, a number or an address.
void keep_compact(hid_t group_properties) {
  H5Pset_link_phase_change(group_properties, 65535, 65535);
  H5Pset_attr_phase_change(group_properties, 65535, 65535);
}

// Dataset and attribute creation without timestamps, so that the same run
// writes the same bytes.
H5Id dataset_properties() {
  H5Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.get(), false);
  return dcpl;
}

}  // namespace

H5Id& H5Id::operator=(H5Id&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = -1;
  }
  return *this;
}

H5Id::~H5Id() {
  if (id_ >= 0 && closer_) closer_(id_);
}

H5File::H5File(H5File&& o) noexcept
    : file_(std::move(o.file_)),
      source_(std::move(o.source_)),
      written_(std::move(o.written_)) {
  // The library holds a pointer to *written_, which moves with it.
}

H5File::~H5File() { file_ = H5Id(); }

namespace {

// The core driver's buffer goes through these (H5Pset_file_image_callbacks):
// when the file is closed its final bytes are kept, not freed. (The
// library's own image of a file still open, H5Fget_file_image, carries a
// wrong superblock checksum in the 1.8 format.)
struct Written {
  std::string bytes;
  size_t size = 0;
};
void* image_malloc(size_t size, H5FD_file_image_op_t, void* user) {
  static_cast<Written*>(user)->size = size;
  return std::calloc(1, size);
}
void* image_memcpy(void* dst, const void* src, size_t size, H5FD_file_image_op_t, void*) {
  return std::memcpy(dst, src, size);
}
void* image_realloc(void* ptr, size_t size, H5FD_file_image_op_t, void* user) {
  void* p = std::realloc(ptr, size);
  if (p) static_cast<Written*>(user)->size = size;
  return p;
}
herr_t image_free(void* ptr, H5FD_file_image_op_t op, void* user) {
  Written* w = static_cast<Written*>(user);
  if (ptr && op == H5FD_FILE_IMAGE_OP_FILE_CLOSE) w->bytes.assign(static_cast<const char*>(ptr), w->size);
  std::free(ptr);
  return 0;
}
void* udata_copy(void* user) { return user; }
herr_t udata_free(void*) { return 0; }

}  // namespace

struct H5File::WrittenBytes : Written {};

H5File H5File::create() {
  silence_hdf5();
  H5File f;
  f.written_ = std::make_unique<WrittenBytes>();
  H5Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl.get(), 1 << 16, false);
  H5FD_file_image_callbacks_t callbacks = {image_malloc, image_memcpy, image_realloc, image_free,
                                           udata_copy,   udata_free,   f.written_.get()};
  H5Pset_file_image_callbacks(fapl.get(), &callbacks);
  // Closing the file closes what is still open in it, so that image() has
  // the final bytes at once.
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  // The 1.10 file format: its superblock and object headers (attributes and
  // the place of each dataset's single chunk included) carry checksums that
  // the library verifies on read, and the chunks carry Fletcher32, so a
  // damaged file is an error rather than wrong numbers. (The 1.8 format
  // indexes chunks by B-trees without checksums, which the library follows
  // wherever a damaged one points.)
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110);
  H5Id fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_obj_track_times(fcpl.get(), false);
  keep_compact(fcpl.get());
  f.file_ = H5Id(H5Fcreate("gr-tools-memory.h5", H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose);
  if (!f.file_.valid()) throw std::runtime_error("cannot create an in-memory HDF5 file");
  return f;
}

namespace {

uint64_t little_endian(const std::string& bytes, size_t at, int width) {
  uint64_t v = 0;
  for (int k = width - 1; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<size_t>(k)]);
  return v;
}

// Whether the global heap collections of an image, where the texts lie,
// hang together. HDF5 keeps no checksum on them and (1.10) reads an
// object's size and index as they stand: a damaged one makes it read past
// its buffer. So every object must end inside its collection, the free
// space fill the rest, and the indices be 1 .. n, each once (as a file
// written in one go has them), so that a damaged index leaves a gap.
bool heaps_intact(const std::string& bytes) {
  static const std::string signature = "GCOL\x01";
  for (size_t at = bytes.find(signature); at != std::string::npos; at = bytes.find(signature, at + 1)) {
    if (bytes.size() - at < 16) return false;
    const uint64_t size = little_endian(bytes, at + 8, 8);
    if (size < 16 || size > bytes.size() - at) return false;
    const size_t end = at + static_cast<size_t>(size);
    std::vector<bool> seen;
    size_t count = 0;
    for (size_t p = at + 16; end - p >= 16;) {
      const uint64_t index = little_endian(bytes, p, 2), length = little_endian(bytes, p + 8, 8);
      if (index == 0) {  // free space, header included: the rest of the collection
        if (length != end - p) return false;
        break;
      }
      if (length > end - p - 16 || ((length + 7) & ~uint64_t{7}) > end - p - 16) return false;
      if (seen.size() <= index) seen.resize(index + 1, false);
      if (seen[index]) return false;
      seen[index] = true;
      ++count;
      p += 16 + static_cast<size_t>((length + 7) & ~uint64_t{7});
    }
    if (seen.size() > count + 1) return false;  // an index above the count: a gap
  }
  return true;
}

}  // namespace

namespace {
const char hdf5_signature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
}  // namespace

H5File H5File::open_image(const std::string& bytes, const std::string& source) {
  silence_hdf5();
  if (bytes.empty()) throw data_error(source, "empty input, expected an HDF5 file");
  if (bytes.size() < 8 || std::memcmp(bytes.data(), hdf5_signature, 8) != 0)
    throw data_error(source, "not an HDF5 file");
  if (!heaps_intact(bytes)) throw data_error(source, "HDF5 file is damaged (its texts' global heap)");
  H5File f;
  f.source_ = source;
  // The core driver takes a copy of the image (H5LTopen_file_image leaks a
  // little at every open).
  H5Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl.get(), 1 << 16, false);
  if (H5Pset_file_image(fapl.get(), const_cast<char*>(bytes.data()), bytes.size()) < 0)
    throw std::runtime_error("cannot hand the file image to HDF5");
  f.file_ = H5Id(H5Fopen("gr-tools-image.h5", H5F_ACC_RDONLY, fapl.get()), H5Fclose);
  if (!f.file_.valid()) throw data_error(source, "HDF5 file is truncated or damaged");
  return f;
}

H5File H5File::read(const std::string& path) {
  const std::string source = path == "-" ? "standard input" : path;
  // The signature is the first 8 bytes: anything else is refused as soon as
  // they are read, not once all of it is (/dev/zero never ends).
  auto signature = [&](const std::string& bytes, size_t from) {
    if (from < 8 && bytes.size() >= 8 && std::memcmp(bytes.data(), hdf5_signature, 8) != 0)
      throw data_error(source, "not an HDF5 file");
  };
  return open_image(read_all(path, signature), source);
}

std::string H5File::format() const {
  if (!h5::has_attr(id(), "format")) throw data_error(source_, "no 'format' attribute: not a gr-tools file");
  return h5::read_attr_string(id(), "format", source_);
}

std::string H5File::image() {
  if (!written_) throw std::logic_error("image() of a file not made by create()");
  file_ = H5Id();  // closing hands the final bytes to image_free
  std::string bytes = std::move(written_->bytes);
  written_.reset();
  // The buffer runs to the driver's last increment; the file ends where its
  // superblock (version 3, at 0) says: its end-of-file address, bytes 28-35.
  uint64_t end = 0;
  if (bytes.size() < 48 || bytes[8] != 3) throw std::runtime_error("unexpected HDF5 superblock");
  for (int k = 7; k >= 0; --k) end = (end << 8) | static_cast<unsigned char>(bytes[28 + k]);
  if (end > bytes.size()) throw std::runtime_error("HDF5 end of file past its image");
  bytes.resize(end);
  return bytes;
}

namespace h5 {

bool exists(hid_t loc, const std::string& path) {
  // Check each component: H5Lexists fails on a missing intermediate group.
  size_t pos = 0;
  while (true) {
    size_t next = path.find('/', pos);
    std::string prefix = path.substr(0, next);
    if (!prefix.empty() && H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

H5Id create_group(hid_t loc, const std::string& name, size_t links) {
  H5Id gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(gcpl.get(), false);
  keep_compact(gcpl.get());
  // The header sized at once for the links it will hold (the library takes
  // at most 65535 as the estimate): grown one link at a time, each new link
  // searches the whole header for room, a cost that grows as their square.
  if (links > 0) H5Pset_est_link_info(gcpl.get(), static_cast<unsigned>(std::min<size_t>(links, 65535)), 8);
  H5Id g(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) throw std::runtime_error("cannot create group " + name);
  return g;
}

H5Id open_group(hid_t loc, const std::string& name, const std::string& source) {
  if (!exists(loc, name)) throw data_error(source, "missing group " + object_name(loc, name));
  H5Id g(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.valid()) throw data_error(source, object_name(loc, name) + " is not a group");
  return g;
}

namespace {

// One dataset of rows x cols (cols == 0: 1-D), stored as file_type, with its
// "units" attribute unless units is empty.
void write_array(hid_t loc, const std::string& name, hid_t file_type, hid_t memory_type, const void* data,
                 size_t rows, size_t cols, const std::string& units, Compression compression) {
  hsize_t dims[2] = {rows, cols};
  H5Id space(H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose);
  H5Id dcpl = dataset_properties();
  // One chunk with a Fletcher32 checksum, verified by every read; last in
  // the pipeline, so that it checks the bytes as stored, before zlib sees them.
  if (rows > 0) {
    H5Pset_chunk(dcpl.get(), cols ? 2 : 1, dims);
    if (compression == Compression::deflate) {
      H5Pset_shuffle(dcpl.get());
      H5Pset_deflate(dcpl.get(), 6);
    }
    H5Pset_fletcher32(dcpl.get());
  }
  H5Id set(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
  if (!set.valid() || (rows > 0 && H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
    throw std::runtime_error("cannot write dataset " + name);
  if (!units.empty()) write_attr(set.get(), "units", units);
}

}  // namespace

void write_doubles(hid_t loc, const std::string& name, const double* data, size_t rows, size_t cols,
                   const std::string& units, Compression compression) {
  write_array(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, rows, cols, units, compression);
}

void write_doubles(hid_t loc, const std::string& name, const double* data, size_t rows, size_t cols) {
  write_doubles(loc, name, data, rows, cols, "");
}

void write_longs(hid_t loc, const std::string& name, const long* data, size_t rows) {
  write_array(loc, name, H5T_STD_I64LE, H5T_NATIVE_LONG, data, rows, 0, "", Compression::none);
}

void write_longs(hid_t loc, const std::string& name, const long* data, size_t rows, size_t cols,
                 const std::string& units, Compression compression) {
  write_array(loc, name, H5T_STD_I64LE, H5T_NATIVE_LONG, data, rows, cols, units, compression);
}

void write_pairs(hid_t loc, const std::string& name, const std::vector<double>& a, const std::vector<double>& b,
                 const std::string& units, Compression compression) {
  std::vector<double> out(2 * a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    out[2 * i] = a[i];
    out[2 * i + 1] = b[i];
  }
  write_doubles(loc, name, out.data(), a.size(), 2, units, compression);
}

void write_pairs(hid_t loc, const std::string& name, const std::vector<double>& a, const std::vector<double>& b) {
  write_pairs(loc, name, a, b, "");
}

void read_pairs(hid_t loc, const std::string& name, size_t rows, const std::string& source, std::vector<double>& a,
                std::vector<double>& b) {
  const std::vector<double> in = read_doubles(loc, name, rows, 2, source);
  a.resize(rows);
  b.resize(rows);
  for (size_t i = 0; i < rows; ++i) {
    a[i] = in[2 * i];
    b[i] = in[2 * i + 1];
  }
}

namespace {
H5Id open_dataset(hid_t loc, const std::string& name, const std::string& source, std::vector<hsize_t>& dims) {
  if (!exists(loc, name)) throw data_error(source, "missing dataset " + object_name(loc, name));
  H5Id set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) throw data_error(source, object_name(loc, name) + " is not a dataset");
  H5Id space(H5Dget_space(set.get()), H5Sclose);
  int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) throw data_error(source, object_name(loc, name) + " has rank " + std::to_string(rank));
  dims.assign(static_cast<size_t>(rank), 0);
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return set;
}
}  // namespace

size_t length(hid_t loc, const std::string& name, const std::string& source) {
  std::vector<hsize_t> dims;
  open_dataset(loc, name, source, dims);
  return static_cast<size_t>(dims[0]);
}

namespace {
template <class T>
std::vector<T> read_array(hid_t loc, const std::string& name, size_t rows, size_t cols, const std::string& source,
                          hid_t memory_type) {
  std::vector<hsize_t> dims;
  H5Id set = open_dataset(loc, name, source, dims);
  bool shape_ok = cols == 0 ? (dims.size() == 1 && dims[0] == rows)
                            : (dims.size() == 2 && dims[0] == rows && dims[1] == cols);
  if (!shape_ok)
    throw data_error(source, object_name(loc, name) + " should be " + std::to_string(rows) +
                                 (cols ? " x " + std::to_string(cols) : std::string(" long")));
  std::vector<T> out(rows * (cols ? cols : 1));
  if (!out.empty() && H5Dread(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    throw data_error(source, "cannot read " + object_name(loc, name) + ": damaged (checksum) or truncated file");
  return out;
}
}  // namespace

std::vector<double> read_doubles(hid_t loc, const std::string& name, size_t rows, size_t cols,
                                 const std::string& source) {
  return read_array<double>(loc, name, rows, cols, source, H5T_NATIVE_DOUBLE);
}

std::vector<long> read_longs(hid_t loc, const std::string& name, size_t rows, size_t cols, const std::string& source) {
  return read_array<long>(loc, name, rows, cols, source, H5T_NATIVE_LONG);
}

void write_attr(hid_t loc, const std::string& name, double value) { write_attr(loc, name, std::vector<double>{value}); }

void write_attr(hid_t loc, const std::string& name, const std::vector<double>& values) {
  hsize_t n = values.size();
  H5Id space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  H5Id attr(H5Acreate2(loc, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, values.data()) < 0)
    throw std::runtime_error("cannot write attribute " + name);
}

void write_attr(hid_t loc, const std::string& name, double value, const std::string& units) {
  write_attr(loc, name, std::vector<double>{value}, units);
}

void write_attr(hid_t loc, const std::string& name, const std::vector<double>& values, const std::string& units) {
  write_attr(loc, name, values);
  write_attr(loc, name + "_units", units);
}

void write_count(hid_t loc, const std::string& name, long value) {
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Id attr(H5Acreate2(loc, name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_LONG, &value) < 0)
    throw std::runtime_error("cannot write attribute " + name);
}

// A variable-length UTF-8 string: h5py reads it as str (a fixed-length one
// as bytes). Its characters lie in the file's global heap, which carries no
// checksum (the attribute that points there does): readers check every
// string they act on against what it may be.
void write_attr(hid_t loc, const std::string& name, const std::string& value) {
  H5Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Id attr(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const char* text = value.c_str();
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), &text) < 0)
    throw std::runtime_error("cannot write attribute " + name);
}

bool has_attr(hid_t loc, const std::string& name) { return H5Aexists(loc, name.c_str()) > 0; }

namespace {
H5Id open_attr(hid_t loc, const std::string& name, const std::string& source) {
  if (!has_attr(loc, name)) throw data_error(source, "missing attribute " + name + " on " + object_name(loc, ""));
  return H5Id(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
}
}  // namespace

std::vector<double> read_attr_doubles(hid_t loc, const std::string& name, size_t count, const std::string& source) {
  H5Id attr = open_attr(loc, name, source);
  H5Id space(H5Aget_space(attr.get()), H5Sclose);
  H5Id type(H5Aget_type(attr.get()), H5Tclose);
  hssize_t n = H5Sget_simple_extent_npoints(space.get());
  const H5T_class_t kind = H5Tget_class(type.get());
  if ((kind != H5T_FLOAT && kind != H5T_INTEGER) || n != static_cast<hssize_t>(count))
    throw data_error(source, "attribute " + name + " should be " + std::to_string(count) + " number(s)");
  std::vector<double> out(count);
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, out.data()) < 0) throw data_error(source, "cannot read attribute " + name);
  return out;
}

double read_attr_double(hid_t loc, const std::string& name, const std::string& source) {
  return read_attr_doubles(loc, name, 1, source)[0];
}

long read_count(hid_t loc, const std::string& name, long lo, long hi, const std::string& source) {
  // Older layouts stored counts as doubles: read either, and check.
  const double v = read_attr_double(loc, name, source);
  if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v))
    throw data_error(source, "attribute " + object_name(loc, name) + " should be a whole number from " +
                                 std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<long>(v);
}

std::string read_attr_string(hid_t loc, const std::string& name, const std::string& source) {
  H5Id attr = open_attr(loc, name, source);
  H5Id type(H5Aget_type(attr.get()), H5Tclose);
  H5Id space(H5Aget_space(attr.get()), H5Sclose);
  // One string, of a sane size: the read below writes npoints x size bytes.
  if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1)
    throw data_error(source, "attribute " + name + " is not a string");
  if (H5Tis_variable_str(type.get()) > 0) {
    char* s = nullptr;
    H5Id mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    if (H5Aread(attr.get(), mem.get(), &s) < 0) throw data_error(source, "cannot read attribute " + name);
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  const size_t size = H5Tget_size(type.get());
  if (size == 0 || size > (size_t{1} << 26)) throw data_error(source, "attribute " + name + " is not a string");
  std::string out(size, '\0');
  if (H5Aread(attr.get(), type.get(), out.data()) < 0) throw data_error(source, "cannot read attribute " + name);
  out.resize(std::strlen(out.c_str()));
  return out;
}

int check_layout(hid_t loc, const std::string& format, int oldest, int newest, const std::string& source) {
  if (!has_attr(loc, "format")) throw data_error(source, "no 'format' attribute: not a gr-tools file");
  const std::string found = read_attr_string(loc, "format", source);
  if (found != format) throw data_error(source, "layout '" + found + "' where a " + format + " was expected");
  const double v = read_attr_double(loc, "format_version", source);
  if (!(v >= oldest && v <= newest) || v != std::floor(v))
    throw data_error(source, format + " format_version " + message_number(v) + " is not supported (this build reads " +
                                 std::to_string(oldest) + " to " + std::to_string(newest) + ")");
  return static_cast<int>(v);
}

namespace {

struct ChecksumVisit {
  std::string unchecked;  // the first dataset without a checksum
};

// The object a hard link points to, opened by its address, not by the link's
// path (looked up link by link through each group's header); others by name.
H5Id open_linked(hid_t group, const char* name, const H5L_info_t* info) {
  if (info->type != H5L_TYPE_HARD) return H5Id(H5Oopen(group, name, H5P_DEFAULT), H5Oclose);
#if H5_VERSION_GE(1, 12, 0)
  return H5Id(H5Oopen_by_token(group, info->u.token), H5Oclose);
#else
  return H5Id(H5Oopen_by_addr(group, info->u.address), H5Oclose);
#endif
}

herr_t visit_link(hid_t group, const char* name, const H5L_info_t* info, void* data) {
  H5Id object = open_linked(group, name, info);
  if (!object.valid() || H5Iget_type(object.get()) != H5I_DATASET) return 0;
  H5Id space(H5Dget_space(object.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) == 0) return 0;  // written without a chunk: nothing to check
  H5Id dcpl(H5Dget_create_plist(object.get()), H5Pclose);
  unsigned flags = 0;
  size_t count = 0;
  unsigned config = 0;
  const bool checked = H5Pget_layout(dcpl.get()) == H5D_CHUNKED &&
                       H5Pget_filter_by_id2(dcpl.get(), H5Z_FILTER_FLETCHER32, &flags, &count, nullptr, 0, nullptr,
                                            &config) >= 0;
  if (checked) return 0;
  static_cast<ChecksumVisit*>(data)->unchecked = object_name(group, name);
  return 1;  // stop
}

struct MemberVisit {
  const std::function<void(const std::string&, hid_t)>* visit;
  const std::string* source;
  std::exception_ptr failure;
};

herr_t visit_member(hid_t group, const char* name, const H5L_info_t* info, void* data) {
  MemberVisit& v = *static_cast<MemberVisit*>(data);
  try {
    H5Id object = open_linked(group, name, info);
    if (!object.valid()) throw data_error(*v.source, "HDF5 file is damaged (" + object_name(group, name) + " cannot be opened)");
    (*v.visit)(name, object.get());
    return 0;
  } catch (...) {
    v.failure = std::current_exception();
    return 1;  // stop
  }
}

}  // namespace

void for_each_member(hid_t group, const std::string& source,
                     const std::function<void(const std::string& name, hid_t object)>& visit) {
  MemberVisit v{&visit, &source, nullptr};
  const herr_t status = H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, visit_member, &v);
  if (v.failure) std::rethrow_exception(v.failure);
  if (status < 0) throw data_error(source, "HDF5 file is damaged (its links cannot be followed)");
}

void require_checksums(hid_t loc, const std::string& source) {
  ChecksumVisit visit;
  if (H5Lvisit(loc, H5_INDEX_NAME, H5_ITER_INC, visit_link, &visit) < 0 && visit.unchecked.empty())
    throw data_error(source, "HDF5 file is damaged (its links cannot be followed)");
  if (!visit.unchecked.empty())
    throw data_error(source, "dataset " + visit.unchecked +
                                 " is stored without its Fletcher32 checksum (rewritten by another program?): its "
                                 "numbers cannot be checked");
}

void write_lines(hid_t loc, const std::string& name, const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  write_attr(loc, name, text);
}

std::vector<std::string> read_lines(hid_t loc, const std::string& name, const std::string& source) {
  std::vector<std::string> lines;
  const std::string text = read_attr_string(loc, name, source);
  for (size_t a = 0; a < text.size();) {
    size_t b = text.find('\n', a);
    if (b == std::string::npos) b = text.size();
    if (b > a) lines.push_back(text.substr(a, b - a));
    a = b + 1;
  }
  return lines;
}

}  // namespace h5
}  // namespace gr
