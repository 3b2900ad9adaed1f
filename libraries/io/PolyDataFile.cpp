#include "io/PolyDataFile.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <system_error>

namespace gcsph::io {

void writePolyDataFile(const std::filesystem::path& file, vtkPolyData* data)
{
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw core::Error("cannot create the folder " + file.parent_path().string() + ": " + ec.message());
  const std::filesystem::path tmp = temporaryPathFor(file);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, not base64
  writer->SetCompressorTypeToNone();
  writer->SetByteOrderToLittleEndian();
  if (writer->Write() != 1) {
    std::filesystem::remove(tmp, ec);
    throw core::Error("VTK could not write " + file.string() + " (disk full or folder not writable?)");
  }
  commitTemporary(tmp, file);
}

}  // namespace gcsph::io
