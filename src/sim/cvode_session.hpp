#pragma once
// RAII owner of one CVODE integrator (context, vector, dense matrix and solver) that keeps
// CVODE's last error message (internal to flatarm::sim).

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <string>

namespace flatarm::sim::detail {

class CvodeSession {
 public:
  CvodeSession() = default;
  CvodeSession(const CvodeSession&) = delete;
  CvodeSession& operator=(const CvodeSession&) = delete;
  ~CvodeSession();

  /// Creates everything for n states; false (with message()) on failure.
  bool create(int n, int method, CVRhsFn rhs, double t0, const double* y0, void* user_data);

  void* mem() const noexcept { return mem_; }
  N_Vector y() const noexcept { return y_; }
  double* data() const noexcept { return N_VGetArrayPointer(y_); }

  /// "<call> failed (<FLAG_NAME>): <CVODE's message>", or false-free success.
  bool check(int flag, const char* call);
  const std::string& message() const noexcept { return message_; }
  int flag() const noexcept { return flag_; }

 private:
  static void on_error(int code, const char* module, const char* function, char* msg, void* self);

  SUNContext ctx_{nullptr};
  N_Vector y_{nullptr};
  SUNMatrix A_{nullptr};
  SUNLinearSolver ls_{nullptr};
  void* mem_{nullptr};
  std::string cvode_text_;  ///< the handler's last error text
  std::string message_;
  int flag_{0};
};

}  // namespace flatarm::sim::detail
