// The 6-element N_Vector (nvector_fixed6.h): NVECTOR_SERIAL's operations with the length fixed
// at compile time, in the same arithmetic order (results agree bitwise with NVECTOR_SERIAL).
#include "nvector_fixed6.h"

#include <cmath>
#include <new>

namespace dustflow::cvode_detail {
namespace {

constexpr int N = kFixedLength;

/// Content and data in one allocation; the content's own_data stays false (the block owns it).
struct Block {
  _N_VectorContent_Serial content;
  alignas(64) realtype data[N];
};

inline realtype* d(N_Vector v) { return static_cast<N_VectorContent_Serial>(v->content)->data; }

N_Vector_ID vectorId(N_Vector) { return SUNDIALS_NVEC_SERIAL; }  // serial content layout

N_Vector cloneEmpty(N_Vector w) {  // the ops without content
  N_Vector v = N_VNewEmpty(w->sunctx);
  if (!v) return nullptr;
  if (N_VCopyOps(w, v) != 0) {
    N_VFreeEmpty(v);
    return nullptr;
  }
  return v;
}

N_Vector clone(N_Vector w) {
  N_Vector v = cloneEmpty(w);
  if (!v) return nullptr;
  Block* b = new (std::nothrow) Block;
  if (!b) {
    N_VFreeEmpty(v);
    return nullptr;
  }
  b->content.length = N;
  b->content.own_data = SUNFALSE;
  b->content.data = b->data;
  v->content = &b->content;
  return v;
}

void destroy(N_Vector v) {
  if (!v) return;
  delete reinterpret_cast<Block*>(v->content);  // content is the first member
  v->content = nullptr;
  N_VFreeEmpty(v);
}

void space(N_Vector, sunindextype* lrw, sunindextype* liw) {
  *lrw = N;
  *liw = 1;
}
realtype* arrayPointer(N_Vector v) { return d(v); }
void setArrayPointer(realtype* p, N_Vector v) {
  static_cast<N_VectorContent_Serial>(v->content)->data = p;
}
void* communicator(N_Vector) { return nullptr; }
sunindextype length(N_Vector) { return N; }

// NVECTOR_SERIAL's special cases, which round differently: a = b gives a (x + y), a = -b
// gives a (x - y).
void linearSum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const realtype *xd = d(x), *yd = d(y);
  realtype* zd = d(z);
  if (a == b && !(a == 1.0 || a == -1.0)) {
    for (int i = 0; i < N; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b && !(a == 1.0 || a == -1.0)) {
    for (int i = 0; i < N; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (int i = 0; i < N; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}
void constant(realtype c, N_Vector z) {
  realtype* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = c;
}
void prod(N_Vector x, N_Vector y, N_Vector z) {
  const realtype *xd = d(x), *yd = d(y);
  realtype* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = xd[i] * yd[i];
}
void div(N_Vector x, N_Vector y, N_Vector z) {
  const realtype *xd = d(x), *yd = d(y);
  realtype* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = xd[i] / yd[i];
}
void scale(realtype c, N_Vector x, N_Vector z) {
  const realtype* xd = d(x);
  realtype* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = c * xd[i];
}
void absolute(N_Vector x, N_Vector z) {
  const realtype* xd = d(x);
  realtype* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = std::abs(xd[i]);
}
void inv(N_Vector x, N_Vector z) {
  const realtype* xd = d(x);
  realtype* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = 1.0 / xd[i];
}
void addConst(N_Vector x, realtype b, N_Vector z) {
  const realtype* xd = d(x);
  realtype* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = xd[i] + b;
}
realtype dotProd(N_Vector x, N_Vector y) {
  const realtype *xd = d(x), *yd = d(y);
  realtype s = 0.0;
  for (int i = 0; i < N; ++i) s += xd[i] * yd[i];
  return s;
}
realtype maxNorm(N_Vector x) {
  const realtype* xd = d(x);
  realtype m = 0.0;
  for (int i = 0; i < N; ++i) m = std::abs(xd[i]) > m ? std::abs(xd[i]) : m;
  return m;
}
realtype wSqrSum(N_Vector x, N_Vector w) {
  const realtype *xd = d(x), *wd = d(w);
  realtype s = 0.0;
  for (int i = 0; i < N; ++i) {
    const realtype p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}
realtype wSqrSumMask(N_Vector x, N_Vector w, N_Vector id) {
  const realtype *xd = d(x), *wd = d(w), *idd = d(id);
  realtype s = 0.0;
  for (int i = 0; i < N; ++i) {
    if (idd[i] > 0.0) {
      const realtype p = xd[i] * wd[i];
      s += p * p;
    }
  }
  return s;
}
realtype wrmsNorm(N_Vector x, N_Vector w) { return std::sqrt(wSqrSum(x, w) / N); }
realtype wrmsNormMask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(wSqrSumMask(x, w, id) / N);
}
realtype minimum(N_Vector x) {
  const realtype* xd = d(x);
  realtype m = xd[0];
  for (int i = 1; i < N; ++i) m = xd[i] < m ? xd[i] : m;
  return m;
}
realtype wl2Norm(N_Vector x, N_Vector w) { return std::sqrt(wSqrSum(x, w)); }
realtype l1Norm(N_Vector x) {
  const realtype* xd = d(x);
  realtype s = 0.0;
  for (int i = 0; i < N; ++i) s += std::abs(xd[i]);
  return s;
}
void compare(realtype c, N_Vector x, N_Vector z) {
  const realtype* xd = d(x);
  realtype* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}
booleantype invTest(N_Vector x, N_Vector z) {
  const realtype* xd = d(x);
  realtype* zd = d(z);
  bool ok = true;
  for (int i = 0; i < N; ++i) {
    if (xd[i] == 0.0)
      ok = false;
    else
      zd[i] = 1.0 / xd[i];
  }
  return ok ? SUNTRUE : SUNFALSE;
}
booleantype constrMask(N_Vector c, N_Vector x, N_Vector m) {
  const realtype *cd = d(c), *xd = d(x);
  realtype* md = d(m);
  bool violated = false;
  for (int i = 0; i < N; ++i) {
    md[i] = 0.0;
    if (cd[i] == 0.0) continue;
    const bool test = (std::abs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) ||
                      (std::abs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0);
    if (test) {
      violated = true;
      md[i] = 1.0;
    }
  }
  return violated ? SUNFALSE : SUNTRUE;
}
realtype minQuotient(N_Vector num, N_Vector denom) {
  const realtype *nd = d(num), *dd = d(denom);
  realtype m = BIG_REAL;
  bool none = true;
  for (int i = 0; i < N; ++i) {
    if (dd[i] == 0.0) continue;
    const realtype q = nd[i] / dd[i];
    m = none ? q : (q < m ? q : m);
    none = false;
  }
  return m;
}

// --- fused and vector-array operations (as NVECTOR_SERIAL computes them) ---
int linearCombination(int nv, realtype* c, N_Vector* X, N_Vector z) {
  realtype* zd = d(z);
  int first = 1;
  if (X[0] == z) {
    if (c[0] != 1.0)
      for (int j = 0; j < N; ++j) zd[j] *= c[0];
  } else {
    const realtype* xd = d(X[0]);
    for (int j = 0; j < N; ++j) zd[j] = c[0] * xd[j];
  }
  for (int i = first; i < nv; ++i) {
    const realtype* xd = d(X[i]);
    for (int j = 0; j < N; ++j) zd[j] += c[i] * xd[j];
  }
  return 0;
}
int scaleAddMulti(int nv, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const realtype* xd = d(x);
  for (int i = 0; i < nv; ++i) {
    const realtype* yd = d(Y[i]);
    realtype* zd = d(Z[i]);
    for (int j = 0; j < N; ++j) zd[j] = a[i] * xd[j] + yd[j];
  }
  return 0;
}
int dotProdMulti(int nv, N_Vector x, N_Vector* Y, realtype* out) {
  for (int i = 0; i < nv; ++i) out[i] = dotProd(x, Y[i]);
  return 0;
}
int linearSumArray(int nv, realtype a, N_Vector* X, realtype b, N_Vector* Y, N_Vector* Z) {
  for (int i = 0; i < nv; ++i) linearSum(a, X[i], b, Y[i], Z[i]);
  return 0;
}
int scaleArray(int nv, realtype* c, N_Vector* X, N_Vector* Z) {
  for (int i = 0; i < nv; ++i) scale(c[i], X[i], Z[i]);
  return 0;
}
int constArray(int nv, realtype c, N_Vector* Z) {
  for (int i = 0; i < nv; ++i) constant(c, Z[i]);
  return 0;
}
int wrmsNormArray(int nv, N_Vector* X, N_Vector* W, realtype* nrm) {
  for (int i = 0; i < nv; ++i) nrm[i] = wrmsNorm(X[i], W[i]);
  return 0;
}
int wrmsNormMaskArray(int nv, N_Vector* X, N_Vector* W, N_Vector id, realtype* nrm) {
  for (int i = 0; i < nv; ++i) nrm[i] = wrmsNormMask(X[i], W[i], id);
  return 0;
}
int scaleAddMultiArray(int nv, int ns, realtype* a, N_Vector* X, N_Vector** Y, N_Vector** Z) {
  for (int i = 0; i < nv; ++i) {
    const realtype* xd = d(X[i]);
    for (int j = 0; j < ns; ++j) {
      const realtype* yd = d(Y[j][i]);
      realtype* zd = d(Z[j][i]);
      for (int k = 0; k < N; ++k) zd[k] = a[j] * xd[k] + yd[k];
    }
  }
  return 0;
}
int linearCombinationArray(int nv, int ns, realtype* c, N_Vector** X, N_Vector* Z) {
  for (int i = 0; i < nv; ++i) {
    // Z[i] = sum_j c[j] X[j][i], in NVECTOR_SERIAL's order
    realtype* zd = d(Z[i]);
    if (X[0][i] == Z[i]) {
      if (c[0] != 1.0)
        for (int k = 0; k < N; ++k) zd[k] *= c[0];
    } else {
      const realtype* xd = d(X[0][i]);
      for (int k = 0; k < N; ++k) zd[k] = c[0] * xd[k];
    }
    for (int j = 1; j < ns; ++j) {
      const realtype* xd = d(X[j][i]);
      for (int k = 0; k < N; ++k) zd[k] += c[j] * xd[k];
    }
  }
  return 0;
}

void installOps(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvgetvectorid = vectorId;
  o->nvclone = clone;
  o->nvcloneempty = cloneEmpty;
  o->nvdestroy = destroy;
  o->nvspace = space;
  o->nvgetarraypointer = arrayPointer;
  o->nvsetarraypointer = setArrayPointer;
  o->nvgetcommunicator = communicator;
  o->nvgetlength = length;
  o->nvlinearsum = linearSum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvdiv = div;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inv;
  o->nvaddconst = addConst;
  o->nvdotprod = dotProd;
  o->nvmaxnorm = maxNorm;
  o->nvwrmsnorm = wrmsNorm;
  o->nvwrmsnormmask = wrmsNormMask;
  o->nvmin = minimum;
  o->nvwl2norm = wl2Norm;
  o->nvl1norm = l1Norm;
  o->nvcompare = compare;
  o->nvinvtest = invTest;
  o->nvconstrmask = constrMask;
  o->nvminquotient = minQuotient;
  o->nvlinearcombination = linearCombination;
  o->nvscaleaddmulti = scaleAddMulti;
  o->nvdotprodmulti = dotProdMulti;
  o->nvlinearsumvectorarray = linearSumArray;
  o->nvscalevectorarray = scaleArray;
  o->nvconstvectorarray = constArray;
  o->nvwrmsnormvectorarray = wrmsNormArray;
  o->nvwrmsnormmaskvectorarray = wrmsNormMaskArray;
  o->nvscaleaddmultivectorarray = scaleAddMultiArray;
  o->nvlinearcombinationvectorarray = linearCombinationArray;
  o->nvdotprodlocal = dotProd;
  o->nvmaxnormlocal = maxNorm;
  o->nvminlocal = minimum;
  o->nvl1normlocal = l1Norm;
  o->nvinvtestlocal = invTest;
  o->nvconstrmasklocal = constrMask;
  o->nvminquotientlocal = minQuotient;
  o->nvwsqrsumlocal = wSqrSum;
  o->nvwsqrsummasklocal = wSqrSumMask;
}

}  // namespace

N_Vector newFixed6Vector(SUNContext ctx) {
  N_Vector proto = N_VNewEmpty(ctx);
  if (!proto) return nullptr;
  installOps(proto);
  N_Vector v = clone(proto);
  N_VFreeEmpty(proto);
  return v;
}

bool isFixed6Vector(N_Vector v) { return v && v->ops && v->ops->nvclone == clone; }

}  // namespace dustflow::cvode_detail
