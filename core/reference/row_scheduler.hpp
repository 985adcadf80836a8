// Rows of an image shared among worker threads, one at a time, while the calling thread reports
// progress: how every reference tracer spreads its pixels over the cores.
#pragma once

#include <functional>

namespace aolab {

// Called now and then from the calling thread with the rows finished so far. If it throws, the
// work stops and the exception is rethrown to the caller: the way to cancel a trace.
using ReferenceProgress = std::function<void(int rows_done, int rows_total)>;

// A worker's own row function (it may hold per-thread state, such as a ray packet).
using RowWork = std::function<void(int row)>;

// Runs every row in [0, rows) once, on as many threads as there are cores, each thread calling
// the RowWork that `make_worker` made for it. The first exception (of a worker or of `progress`)
// stops the others after their current row and is rethrown here.
void trace_rows(int rows, const ReferenceProgress& progress, const std::function<RowWork()>& make_worker);

}  // namespace aolab
