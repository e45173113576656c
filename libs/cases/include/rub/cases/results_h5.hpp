#pragma once
// HDF5 results (issue 14 item 5): one results.h5 per run folder, next to the CSV
// tables it is made from, readable by h5py and MATLAB's h5read:
//   /history/<column>   rubtm history.csv: t, theta, omega, one dataset per channel
//   /frf/<column>       rubhb frf.csv: omega, stable, <label>:h0 .. :hH, <label>:max
//   /wear/<column>      wear.csv: t, element, cell, angle, wear (float64) and track
//                       (fixed-length strings)
//   /study/<column>     study.csv (a study folder): the parameters and metrics as
//                       float64 (empty cells NaN) when numeric, else strings; case,
//                       status, message as strings
//   /contacts/<column>  contacts.csv: element, revolution, t_start, t_end,
//                       contacts, points (float64)
//   /fft/<column>       fft.csv: frequency_hz, one amplitude column per channel
// Every dataset is one-dimensional (one value per row) with a `units` string
// attribute: "s", "rad", "rad/s", "m", "m/s", "N" from the column's meaning
// (t, theta, omega, a displacement channel, :v, a probe named *force*, wear,
// *incursion*, *gap*, harmonic amplitudes of a displacement), "1" for counts and
// flags, "" where the unit is not known (other probes, metrics). The root has
// the attributes `program` and `source` (the folder) and the file is written
// under a temporary name and renamed. h5read('results.h5', '/history/disk.x').

#include <filesystem>
#include <vector>

namespace rub {

// Writes dir/results.h5 from the tables found in dir (history.csv, frf.csv,
// wear.csv, study.csv, contacts.csv, fft.csv). rubtm and rubhb call it at the
// end of a run with [output] hdf5 = "both" or "only"; rubstudy for its cases. remove_csv: delete those tables afterwards (the "HDF5
// only" option of long runs). Returns the tables converted (file names); throws
// InputError naming the file when a table cannot be read or HDF5 fails.
std::vector<std::filesystem::path> write_results_h5(const std::filesystem::path& dir,
                                                    bool remove_csv = false);

}  // namespace rub
