#include "io/PvdSeries.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Table.hpp"

#include <sstream>

namespace gcsph::io {

std::string formatPvd(const std::vector<PvdEntry>& entries)
{
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <Collection>\n";
  for (const auto& e : entries) {
    if (e.file.find_first_of("\"&<>") != std::string::npos)
      throw core::Error("file name '" + e.file + "' cannot go into a .pvd (it holds one of \" & < >)");
    os << "    <DataSet timestep=\"" << formatNumber(e.time) << "\" group=\"\" part=\"0\" file=\"" << e.file
       << "\"/>\n";
  }
  os << "  </Collection>\n</VTKFile>\n";
  return os.str();
}

void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries)
{
  writeFileAtomically(file, formatPvd(entries));
}

}  // namespace gcsph::io
