#pragma once
// Files written atomically (DESIGN.md, Case directory: never a half-written file): the
// content goes to a hidden temporary sibling ".<name>.tmp-<pid>", is flushed to disk and
// renamed over the final name. A reader (ParaView, a plot script, a regression) sees the
// old file or the new one, never a part of either.
#include <filesystem>
#include <string_view>

namespace gcsph::io {

// The hidden temporary sibling of `file` for this process: <dir>/.<name>.tmp-<pid>.
std::filesystem::path temporaryPathFor(const std::filesystem::path& file);

// Flushes `temporary` to disk and renames it to `file` (replacing it). On failure the
// temporary is removed and an Error naming both paths is thrown.
void commitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& file);

// Writes `content` to `file` through a temporary (creates the parent folders). Throws a
// core::Error naming the file if writing fails; `file` is then unchanged.
void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

}  // namespace gcsph::io
