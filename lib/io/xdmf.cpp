#include "io/xdmf.hpp"

#include <cstdio>

namespace gr {

namespace {

std::string base_name(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Escapes what XML does not take in an attribute or text.
std::string xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string item(const std::string& file, const std::string& path, size_t rows, size_t cols, const char* type,
                 int precision) {
  char dims[64];
  if (cols) std::snprintf(dims, sizeof dims, "%zu %zu", rows, cols);
  else std::snprintf(dims, sizeof dims, "%zu", rows);
  return std::string("<DataItem Format=\"HDF\" DataType=\"") + type + "\" Precision=\"" +
         std::to_string(precision) + "\" Dimensions=\"" + dims + "\">" + xml(file) + ":" + path + "</DataItem>";
}

}  // namespace

std::string xdmf_path(const std::string& path) {
  const size_t slash = path.rfind('/'), dot = path.rfind('.');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return (has_extension ? path.substr(0, dot) : path) + ".xdmf";
}

std::string xdmf_text(const Trajectory& t, const std::string& h5_path) {
  const std::string file = base_name(h5_path);
  const size_t n = t.input.size();
  std::string out =
      "<?xml version=\"1.0\" ?>\n"
      "<!-- gr-trajectory sidecar: the frames of " + xml(file) + " for ParaView's XDMF reader -->\n"
      "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      " <Domain>\n"
      "  <Grid Name=\"trajectory\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  char line[256];
  for (size_t k = 0; k < t.frames.size(); ++k) {
    const Frame& f = t.frames[k];
    const std::string g = frame_group(k);
    std::snprintf(line, sizeof line, "   <Grid Name=\"frame %zu\" GridType=\"Uniform\">\n    <Time Value=\"%.17g\"/>\n", k,
                  f.time);
    out += line;
    std::snprintf(line, sizeof line,
                  "    <Information Name=\"omega\" Value=\"%.17g\"/>\n"
                  "    <Information Name=\"piston\" Value=\"%.17g %.17g\"/>\n",
                  f.omega, f.piston_x, f.piston_y);
    out += line;
    out += "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + std::to_string(n) +
           "\" NodesPerElement=\"1\">\n     " + item(file, "/grains/index", n, 1, "Int", 8) + "\n    </Topology>\n";
    out += "    <Geometry GeometryType=\"XY\">\n     " + item(file, g + "/position", n, 2, "Float", 8) +
           "\n    </Geometry>\n";
    struct Field {
      const char *name, *type, *path;
      size_t cols;
    };
    // The positions again as a point field, the same dataset: meshio's
    // TimeSeriesReader takes one mesh for every step (the first frame's
    // points) and reads only the attributes per step, so the motion reaches
    // it only this way; ParaView moves the geometry itself.
    const std::string position = g + "/position", velocity = g + "/velocity", contacts = g + "/contacts",
                      force = g + "/force";
    const Field fields[] = {{"position", "Vector", position.c_str(), 2},
                            {"radius", "Scalar", "/grains/radius", 0},
                            {"velocity", "Vector", velocity.c_str(), 2},
                            {"contacts", "Scalar", contacts.c_str(), 0},
                            {"force", "Scalar", force.c_str(), 0}};
    for (const Field& a : fields)
      out += std::string("    <Attribute Name=\"") + a.name + "\" AttributeType=\"" + a.type +
             "\" Center=\"Node\">\n     " + item(file, a.path, n, a.cols, "Float", 8) + "\n    </Attribute>\n";
    out += "   </Grid>\n";
  }
  out += "  </Grid>\n </Domain>\n</Xdmf>\n";
  return out;
}

}  // namespace gr
