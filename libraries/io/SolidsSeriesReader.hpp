#pragma once
// Reads bodies' time series (SolidsSeries.hpp has the format) back: one file, or every
// run's file of one body merged in time order.
#include "io/SolidsSeries.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gcsph::io {

// Reads one series file. Every defect throws a core::FatalIOError naming the file and the
// line (and the column where one word is at fault):
//   a missing or unreadable file; a first line other than the title; a header line that is
//   not '# key value(s)', an unknown key (with a did-you-mean hint), a key given twice, a
//   value that is not a number or not finite, or a wrong count of values; a missing key
//   (named on the line of the column names); column names other than the 32 of the format;
//   a row before the column names; a row of the wrong length; a word that is not a number;
//   NaN or infinity; a time that does not increase.
// One defect is not an error: a last line without its newline is a row the writer was
// writing when the run stopped (rows are flushed whole with their newline); it is left out
// and said so in `notes`, even when its words happen to parse (a number may be cut short).
SolidsSeries readSolidsSeries(const std::filesystem::path& file);

// <case>/postProcessing/solids
std::filesystem::path solidsSeriesRoot(const std::filesystem::path& caseRoot);

// The start-time folders under postProcessing/solids, sorted by time (core/TimeName.hpp:
// names that are not times and hidden entries are left out). Empty when there are none.
std::vector<std::string> solidsSeriesStartTimes(const std::filesystem::path& caseRoot);

// The bodies with a series in postProcessing/solids/<startTimeName>: the names of its
// <body>.dat files, sorted.
std::vector<std::string> solidsSeriesBodies(const std::filesystem::path& caseRoot, const std::string& startTimeName);

// The series of `body` over every start-time folder that has one, in time order. A run
// started at T supersedes what earlier runs wrote after T (a restart at T recomputes it):
// rows of earlier folders are kept where t <= T and t is before the later folder's first
// row (times compared to 1e-8 * max(1, |T|)). The header constants must be the same in
// every folder; an Error names the two files and the first constant that differs (pick one
// run: read its file alone). Throws an Error when no folder has the body's file, naming
// the folders looked in.
SolidsSeries readMergedSolidsSeries(const std::filesystem::path& caseRoot, const std::string& body);

// Merges series already read, given with the start time of each (sorted by it): the rule of
// readMergedSolidsSeries.
SolidsSeries mergeSolidsSeries(const std::vector<SolidsSeries>& parts, const std::vector<double>& startTimes);

} // namespace gcsph::io
