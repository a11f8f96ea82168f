#include "cvode_session.hpp"

#include <cstdlib>
#include <memory>
#include <string>

namespace flatarm::sim::detail {

CvodeSession::~CvodeSession() {
  if (mem_) CVodeFree(&mem_);
  if (ls_) SUNLinSolFree(ls_);
  if (A_) SUNMatDestroy(A_);
  if (y_) N_VDestroy(y_);
  if (ctx_) SUNContext_Free(&ctx_);
}

// SUNDIALS fixes this signature, msg included.
void CvodeSession::on_error(int code, const char* module, const char* function,
                            char* msg,  // NOLINT(readability-non-const-parameter)
                            void* self) {
  if (code > 0) return;  // warnings (e.g. t + h == t) are not failures
  auto* s = static_cast<CvodeSession*>(self);
  s->cvode_text_ =
      std::string(module ? module : "CVODE") + " " + (function ? function : "") + ": " + (msg ? msg : "");
}

bool CvodeSession::check(int flag, const char* call) {
  if (flag >= 0) return true;
  flag_ = flag;
  // CVodeGetReturnFlagName returns a malloc'ed string that the caller frees.
  const std::unique_ptr<char, decltype(&std::free)> name(CVodeGetReturnFlagName(flag), &std::free);
  message_ = std::string(call) + " failed (" + (name ? name.get() : "unknown flag") + ")";
  if (!cvode_text_.empty()) message_ += ": " + cvode_text_;
  return false;
}

bool CvodeSession::create(int n, int method, CVRhsFn rhs, double t0, const double* y0, void* user_data) {
  if (SUNContext_Create(nullptr, &ctx_) != 0 || !ctx_) {
    message_ = "SUNContext_Create failed";
    flag_ = -1;
    return false;
  }
  y_ = N_VNew_Serial(n, ctx_);
  if (!y_) {
    message_ = "N_VNew_Serial failed";
    flag_ = -1;
    return false;
  }
  for (int i = 0; i < n; ++i) NV_Ith_S(y_, i) = y0[i];
  mem_ = CVodeCreate(method, ctx_);
  if (!mem_) {
    message_ = "CVodeCreate failed";
    flag_ = -1;
    return false;
  }
  if (!check(CVodeSetErrHandlerFn(mem_, &CvodeSession::on_error, this), "CVodeSetErrHandlerFn")) return false;
  if (!check(CVodeInit(mem_, rhs, t0, y_), "CVodeInit")) return false;
  if (!check(CVodeSetUserData(mem_, user_data), "CVodeSetUserData")) return false;
  A_ = SUNDenseMatrix(n, n, ctx_);
  if (!A_) {
    message_ = "SUNDenseMatrix failed";
    flag_ = -1;
    return false;
  }
  ls_ = SUNLinSol_Dense(y_, A_, ctx_);
  if (!ls_) {
    message_ = "SUNLinSol_Dense failed";
    flag_ = -1;
    return false;
  }
  if (!check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver")) return false;
  return check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
}

}  // namespace flatarm::sim::detail
