/* The plain step of fuzzy k-means and the SQUAREM loop around it, compiled.
 *
 * See paper_lib/method/fuzzy_kmeans.py for the method, the stopping rule and why this is C.
 * Layout (fuzzy_kmeans._padded): the frames as rows of coordinates X (q x n, row-major), t
 * coordinates, then a row of ones, then zeros to a multiple of four; the centres C (k x q),
 * likewise with a column of ones. The distances' ones and zeros add exactly nothing, so the
 * padding never moves; each mean's denominator is the sum of its weights.
 *
 * Same bits on every CPU: no reassociation and no fused multiply-adds (built with
 * -ffp-contract=off, never -ffast-math); every sum runs in a fixed order, the sums over frames
 * in LANES fixed partial sums combined pairwise, which the compiler may put in vector
 * registers of any width without changing a result.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "_simd.h"

/* The squared distance of frame i to the centre c (k x q), in groups of four coordinates, in order. */
static inline double distance(const double *X, Py_ssize_t n, int t, const double *c, Py_ssize_t i)
{
    double d = 0.0;
    for (int j = 0; j < t; j += 4) {
        const double a = X[j * n + i] - c[j], b = X[(j + 1) * n + i] - c[j + 1];
        const double g = X[(j + 2) * n + i] - c[j + 2], h = X[(j + 3) * n + i] - c[j + 3];
        d += (a * a + b * b) + (g * g + h * h);
    }
    return d;
}

/* W[c, i] = max(d_ic, lowest)^(-1/(m-1)) and S[i] = sum_c W[c, i] (c in order). */
HOT static void weights(const double *X, Py_ssize_t n, int t, const double *C, Py_ssize_t k, int q,
                        double m, double lowest, double *W, double *S)
{
    const double e = -1.0 / (m - 1.0);
    const Py_ssize_t whole = n - n % LANES;
    const v8 floor8 = {lowest, lowest, lowest, lowest, lowest, lowest, lowest, lowest};
    memset(S, 0, (size_t)n * sizeof(double));
    for (Py_ssize_t c = 0; c < k; c++) {
        const double *centre = C + c * q;
        double *w = W + c * n;
        for (Py_ssize_t i = 0; i < whole; i += LANES) {
            v8 d = {0};
            for (int j = 0; j < t; j += 4) {
                const v8 a = load8(X + j * n + i) - centre[j], b = load8(X + (j + 1) * n + i) - centre[j + 1];
                const v8 g = load8(X + (j + 2) * n + i) - centre[j + 2], h = load8(X + (j + 3) * n + i) - centre[j + 3];
                d += (a * a + b * b) + (g * g + h * h);
            }
            /* the floor, as a mask: where d < lowest, lowest */
            const lanes low = d < floor8;
            d = pick(d, floor8, low);
            if (m == 2.0) {
                const v8 v = 1.0 / d;
                store8(w + i, v);
                store8(S + i, load8(S + i) + v);
            } else {
                for (int l = 0; l < LANES; l++) {
                    w[i + l] = pow(d[l], e);
                    S[i + l] += w[i + l];
                }
            }
        }
        for (Py_ssize_t i = whole; i < n; i++) {
            const double d = distance(X, n, t, centre, i);
            const double v = m == 2.0 ? 1.0 / (d > lowest ? d : lowest) : pow(d > lowest ? d : lowest, e);
            w[i] = v;
            S[i] += v;
        }
    }
}

/* The new centres out (k x q) from the weights at centres C: u_ic^m = (W[c, i] / S[i])^m and
 * each centre the u^m-weighted mean of the frames (per coordinate, LANES partial sums combined
 * pairwise, then the frames left over, in order). Returns J(C) = sum_i S[i]^(1-m). */
HOT static double means(const double *X, Py_ssize_t n, int t, int q, const double *C, Py_ssize_t k,
                        double m, double *W, double *S, double *out)
{
    double J = 0.0;
    for (Py_ssize_t i = 0; i < n; i++) {
        const double r = 1.0 / S[i];
        J += m == 2.0 ? r : pow(S[i], 1.0 - m);
        S[i] = m == 2.0 ? r * r : pow(r, m);
    }
    const Py_ssize_t whole = n - n % LANES;
    for (Py_ssize_t c = 0; c < k; c++) {
        double *w = W + c * n, *o = out + c * q;
        for (Py_ssize_t i = 0; i < n; i++) w[i] = (m == 2.0 ? w[i] * w[i] : pow(w[i], m)) * S[i];
        /* the denominator: the sum of the weights (the ones row's sum, without its product) */
        v8 s8 = {0};
        for (Py_ssize_t i = 0; i < whole; i += LANES) s8 += load8(w + i);
        double tail = 0.0;
        for (Py_ssize_t i = whole; i < n; i++) tail += w[i];
        const double den = pairwise(s8) + tail;
        /* the coordinates only, in groups of four (a last group may hold the ones row and zeros) */
        for (int j = 0; j < t; j += 4) {
            const double *x0 = X + j * n, *x1 = x0 + n, *x2 = x1 + n, *x3 = x2 + n;
            v8 a0 = {0}, a1 = {0}, a2 = {0}, a3 = {0};
            for (Py_ssize_t i = 0; i < whole; i += LANES) {
                const v8 u = load8(w + i);
                a0 += u * load8(x0 + i);
                a1 += u * load8(x1 + i);
                a2 += u * load8(x2 + i);
                a3 += u * load8(x3 + i);
            }
            double t0 = 0.0, t1 = 0.0, t2 = 0.0, t3 = 0.0;
            for (Py_ssize_t i = whole; i < n; i++) {
                t0 += w[i] * x0[i];
                t1 += w[i] * x1[i];
                t2 += w[i] * x2[i];
                t3 += w[i] * x3[i];
            }
            o[j] = pairwise(a0) + t0;
            o[j + 1] = pairwise(a1) + t1;
            o[j + 2] = pairwise(a2) + t2;
            o[j + 3] = pairwise(a3) + t3;
        }
        if (den > 0.0) {
            for (int j = 0; j < t; j++) o[j] /= den;
            for (int j = t; j < q; j++) o[j] = j == t ? 1.0 : 0.0;
        } else { /* every membership underflowed: the centre stays where it was */
            memcpy(o, C + c * q, (size_t)q * sizeof(double));
        }
    }
    return J;
}

static double step(const double *X, Py_ssize_t n, int t, int q, const double *C, Py_ssize_t k, double m,
                   double lowest, double *W, double *S, double *out)
{
    weights(X, n, t, C, k, q, m, lowest, W, S);
    return means(X, n, t, q, C, k, m, W, S, out);
}

/* The largest distance between corresponding rows of A and B (k x q). */
static double shift(const double *A, const double *B, Py_ssize_t k, int q)
{
    double worst = 0.0;
    for (Py_ssize_t c = 0; c < k; c++) {
        double s = 0.0;
        for (int j = 0; j < q; j++) {
            const double d = A[c * q + j] - B[c * q + j];
            s += d * d;
        }
        if (s > worst) worst = s;
    }
    return sqrt(worst);
}

#define SWAP(a, b) do { double *swap_ = (a); (a) = (b); (b) = swap_; } while (0)

/* SQUAREM (scheme S3) with its monotone safeguard and the SQUAREM package's step cap (longest:
 * 1 at first, x4 when a step at the cap is accepted, /4 when one is refused), or the plain
 * iteration, from the centres in C to a point from which one plain step moves no centre by more than tol; the result is
 * written back to C. Returns 0, or -1 when out of memory. */
static int solve_centres(const double *X, Py_ssize_t n, int t, int q, double *C, Py_ssize_t k, double m,
                         double lowest, double tol, long max_evaluations, int accelerate,
                         long *evaluations, int *converged, double *moved)
{
    const size_t kq = (size_t)k * q;
    double *W = malloc((size_t)k * n * sizeof(double)), *S = malloc((size_t)n * sizeof(double));
    double *buf = malloc(5 * kq * sizeof(double));
    if (!W || !S || !buf) {
        free(W); free(S); free(buf);
        return -1;
    }
    double *c0 = buf, *c1 = buf + kq, *c2 = buf + 2 * kq, *cp = buf + 3 * kq, *cpp = buf + 4 * kq;
    const double *result = NULL;
    memcpy(c0, C, kq * sizeof(double));
    long done = 0;
    double last = INFINITY, longest = 1.0;
    while (done < max_evaluations && !result) {
        step(X, n, t, q, c0, k, m, lowest, W, S, c1);
        done++;
        last = shift(c0, c1, k, q);
        if (last <= tol) { result = c0; break; }
        if (!accelerate || done >= max_evaluations) { SWAP(c0, c1); continue; }
        const double J1 = step(X, n, t, q, c1, k, m, lowest, W, S, c2);
        done++;
        last = shift(c1, c2, k, q);
        if (last <= tol) { result = c1; break; }
        double rr = 0.0, vv = 0.0;
        for (size_t i = 0; i < kq; i++) {
            const double r = c1[i] - c0[i], v = (c2[i] - c1[i]) - r;
            rr += r * r;
            vv += v * v;
        }
        double a = vv > 0.0 ? -sqrt(rr / vv) : -1.0;
        if (a > -1.0) a = -1.0;
        if (a < -longest) a = -longest;
        for (size_t i = 0; i < kq; i++) {
            const double r = c1[i] - c0[i], v = (c2[i] - c1[i]) - r;
            cp[i] = (c0[i] - 2.0 * a * r) + (a * a) * v;
        }
        if (done >= max_evaluations) { SWAP(c0, c2); continue; }
        const double Jp = step(X, n, t, q, cp, k, m, lowest, W, S, cpp);
        done++;
        if (Jp <= J1) {
            last = shift(cp, cpp, k, q);
            if (last <= tol) { result = cp; break; }
            SWAP(c0, cpp);
            if (a == -longest) longest *= 4.0;
        } else { /* the extrapolation would raise the objective: keep the plain result */
            SWAP(c0, c2);
            if (a == -longest && longest > 1.0) longest /= 4.0;
        }
    }
    *converged = result != NULL;
    memcpy(C, result ? result : c0, kq * sizeof(double));
    *evaluations = done;
    *moved = last;
    free(W); free(S); free(buf);
    return 0;
}

static int get_buffers(Py_buffer *x, Py_buffer *c, Py_ssize_t n, int q, Py_ssize_t k, int t)
{
    if (n < 1 || k < 1 || t < 1 || q < t + 1 || q % 4 ||
        x->len != (Py_ssize_t)(q * n * sizeof(double)) || c->len != (Py_ssize_t)(k * q * sizeof(double))) {
        PyErr_SetString(PyExc_ValueError, "_fuzzy: the frames and centres do not have the padded layout of "
                                          "paper_lib.method.fuzzy_kmeans._padded");
        return -1;
    }
    return 0;
}

static PyObject *py_solve(PyObject *self, PyObject *args)
{
    Py_buffer x, c;
    Py_ssize_t n, k;
    int q, t, accelerate;
    double m, lowest, tol;
    long max_evaluations, evaluations = 0;
    int converged = 0, status = 0;
    double moved = 0.0;
    if (!PyArg_ParseTuple(args, "y*niiw*ndddlp", &x, &n, &q, &t, &c, &k, &m, &lowest, &tol, &max_evaluations,
                          &accelerate))
        return NULL;
    if (get_buffers(&x, &c, n, q, k, t) == 0) {
        Py_BEGIN_ALLOW_THREADS
        status = solve_centres(x.buf, n, t, q, c.buf, k, m, lowest, tol, max_evaluations, accelerate,
                               &evaluations, &converged, &moved);
        Py_END_ALLOW_THREADS
        if (status) PyErr_NoMemory();
    } else {
        status = -1;
    }
    PyBuffer_Release(&x);
    PyBuffer_Release(&c);
    if (status) return NULL;
    return Py_BuildValue("lOd", evaluations, converged ? Py_True : Py_False, moved);
}

static PyObject *py_memberships(PyObject *self, PyObject *args)
{
    Py_buffer x, c, u;
    Py_ssize_t n, k;
    int q, t;
    double m, lowest, J = 0.0;
    int status = 0;
    if (!PyArg_ParseTuple(args, "y*niiy*nddw*", &x, &n, &q, &t, &c, &k, &m, &lowest, &u))
        return NULL;
    if (get_buffers(&x, &c, n, q, k, t) || u.len != (Py_ssize_t)(n * k * sizeof(double))) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "_fuzzy: the memberships must be n x k");
        status = -1;
    } else {
        double *W = malloc((size_t)k * n * sizeof(double)), *S = malloc((size_t)n * sizeof(double));
        if (!W || !S) {
            PyErr_NoMemory();
            status = -1;
        } else {
            double *U = u.buf;
            weights(x.buf, n, t, c.buf, k, q, m, lowest, W, S);
            for (Py_ssize_t i = 0; i < n; i++) {
                J += pow(S[i], 1.0 - m);
                for (Py_ssize_t j = 0; j < k; j++) U[i * k + j] = W[j * n + i] / S[i];
            }
        }
        free(W);
        free(S);
    }
    PyBuffer_Release(&x);
    PyBuffer_Release(&c);
    PyBuffer_Release(&u);
    if (status) return NULL;
    return PyFloat_FromDouble(J);
}

static PyMethodDef methods[] = {
    {"solve", py_solve, METH_VARARGS,
     "solve(X, n, q, t, C, k, m, lowest, tol, max_evaluations, accelerate) -> (evaluations, converged, "
     "last move): fuzzy k-means from the centres C, written back to C."},
    {"memberships", py_memberships, METH_VARARGS,
     "memberships(X, n, q, t, C, k, m, lowest, U) -> J: the memberships at centres C into U (n x k)."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_fuzzy",
                                    "The compiled plain step and SQUAREM loop of fuzzy k-means.", -1, methods};

PyMODINIT_FUNC PyInit__fuzzy(void) { return PyModule_Create(&module); }
