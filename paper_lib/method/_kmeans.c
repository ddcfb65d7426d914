/* k-means++ seeding and Lloyd's iterations of each restart, compiled.
 *
 * See paper_lib/method/kmeans.py for what is computed (scikit-learn's KMeans, restart by
 * restart) and why this is C. Layout: the centred frames as rows of coordinates XT (t x npad,
 * row-major), npad = n rounded up to a multiple of eight, the frames past n zero (and never
 * read as frames). A restart whose Lloyd iteration leaves a cluster empty stops and says so;
 * kmeans.py finishes it as scikit-learn does (its relocation order is numpy's argpartition's).
 *
 * Same bits on every CPU, as in _fuzzy.c: no reassociation, no fused multiply-adds
 * (-ffp-contract=off), every sum in one fixed order. A squared distance adds the coordinates'
 * squares as scikit-learn's _euclidean_dense_dense does (groups of four, then the rest).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "_simd.h"

/* The squared distances of the frames 8i..8i+7 to the point p (t), in scikit-learn's order. */
static inline __attribute__((always_inline)) v8 distance8(const double *XT, Py_ssize_t npad, int t,
                                                          const double *p, Py_ssize_t i)
{
    v8 d = {0};
    int j = 0;
    for (; j + 4 <= t; j += 4) {
        const v8 a = load8(XT + j * npad + i) - p[j], b = load8(XT + (j + 1) * npad + i) - p[j + 1];
        const v8 g = load8(XT + (j + 2) * npad + i) - p[j + 2], h = load8(XT + (j + 3) * npad + i) - p[j + 3];
        d += ((a * a + b * b) + g * g) + h * h;
    }
    for (; j < t; j++) {
        const v8 a = load8(XT + j * npad + i) - p[j];
        d += a * a;
    }
    return d;
}

/* out[i] = min(floor[i], |x_i - p|^2) for every frame (npad; floor NULL: no minimum), and their
 * sum (eight partial sums, combined pairwise). */
HOT static double distances(const double *XT, Py_ssize_t npad, int t, const double *p, const double *floor,
                            double *out)
{
    v8 total = {0};
    for (Py_ssize_t i = 0; i < npad; i += 8) {
        v8 d = distance8(XT, npad, t, p, i);
        if (floor) {
            const v8 f = load8(floor + i);
            const lanes less = f < d;
            d = pick(d, f, less);
        }
        total += d;
        store8(out + i, d);
    }
    return pairwise(total);
}

/* Each frame's nearest centre of C (k x t), the first on a tie. */
HOT static void nearest(const double *XT, Py_ssize_t npad, int t, const double *C, Py_ssize_t k,
                        long long *labels)
{
    for (Py_ssize_t i = 0; i < npad; i += 8) {
        v8 best = distance8(XT, npad, t, C, i);
        lanes label = {0};
        for (Py_ssize_t c = 1; c < k; c++) {
            const v8 d = distance8(XT, npad, t, C + c * t, i);
            const lanes less = d < best;
            best = pick(best, d, less);
            label = (label & ~less) | ((lanes){c, c, c, c, c, c, c, c} & less);
        }
        for (int l = 0; l < 8; l++) labels[i + l] = label[l];
    }
}

/* Candidates per k-means++ centre: scikit-learn's 2 + log k is 13 at k = 100,000. */
#define MAX_TRIALS 64

/* |a - b|^2 of two points, in scikit-learn's order. */
static double sum_squares(const double *a, const double *b, int t)
{
    double s = 0.0;
    int j = 0;
    for (; j + 4 <= t; j += 4) {
        const double p = a[j] - b[j], q = a[j + 1] - b[j + 1], r = a[j + 2] - b[j + 2], u = a[j + 3] - b[j + 3];
        s += ((p * p + q * q) + r * r) + u * u;
    }
    for (; j < t; j++) s += (a[j] - b[j]) * (a[j] - b[j]);
    return s;
}

/* k-means++ of one restart (scikit-learn's greedy variant): the frames ids (k) from its draws,
 * the first centre ids[0] given. work: (2 + trials) npad doubles. */
static void seed(const double *XT, const double *X, Py_ssize_t n, Py_ssize_t npad, int t, Py_ssize_t k,
                 int trials, const double *draws, long long *ids, double *work)
{
    double *closest = work, *cumulative = work + npad, *cand = work + 2 * npad;
    long long picked[MAX_TRIALS];
    distances(XT, npad, t, X + ids[0] * t, NULL, closest);
    /* the padding frames: at distance 0 from here on, so that they add nothing */
    for (Py_ssize_t i = n; i < npad; i++) closest[i] = 0.0;
    double potential = distances(XT, npad, t, X + ids[0] * t, closest, closest);
    for (Py_ssize_t c = 1; c < k; c++) {
        double running = 0.0;
        for (Py_ssize_t i = 0; i < n; i++) cumulative[i] = running += closest[i];
        int best = 0;
        double best_potential = INFINITY;
        for (int r = 0; r < trials; r++) {
            const double target = draws[1 + (c - 1) * trials + r] * potential;
            Py_ssize_t lo = 0, hi = n; /* numpy's searchsorted, side "left": the first cumulative >= target */
            while (lo < hi) {
                const Py_ssize_t mid = lo + (hi - lo) / 2;
                if (cumulative[mid] < target) lo = mid + 1; else hi = mid;
            }
            picked[r] = lo < n ? lo : n - 1; /* rounding can put a draw past the end */
            const double p = distances(XT, npad, t, X + picked[r] * t, closest, cand + r * npad);
            if (p < best_potential) { best_potential = p; best = r; }
        }
        potential = best_potential;
        memcpy(closest, cand + best * npad, (size_t)npad * sizeof(double));
        ids[c] = picked[best];
    }
}

/* Lloyd's iterations of one restart from the centres C (k x t), in place. Returns 0, or 1 when
 * an iteration leaves a cluster empty (C, labels and the rest are then not set). */
static int lloyd(const double *XT, const double *X, Py_ssize_t n, Py_ssize_t npad, int t, Py_ssize_t k,
                 double tol, long max_iter, double *C, long long *labels, double *cost, long long *n_iter,
                 double *work, long long *previous)
{
    double *sums = work, *counts = work + k * t;
    int strict = 0;
    long it = 0;
    for (Py_ssize_t i = 0; i < n; i++) previous[i] = -1;
    while (it < max_iter) {
        nearest(XT, npad, t, C, k, labels);
        memset(sums, 0, (size_t)(k * t + k) * sizeof(double));
        for (Py_ssize_t i = 0; i < n; i++) {
            const long long c = labels[i];
            for (int j = 0; j < t; j++) sums[c * t + j] += X[i * t + j];
            counts[c] += 1.0;
        }
        double shift = 0.0;
        for (Py_ssize_t c = 0; c < k; c++) {
            if (counts[c] == 0.0) return 1;
            const double r = 1.0 / counts[c];
            for (int j = 0; j < t; j++) sums[c * t + j] *= r;
            const double s = sqrt(sum_squares(sums + c * t, C + c * t, t));
            shift += s * s;
        }
        strict = 1;
        for (Py_ssize_t i = 0; i < n && strict; i++) strict = labels[i] == previous[i];
        memcpy(C, sums, (size_t)(k * t) * sizeof(double));
        memcpy(previous, labels, (size_t)n * sizeof(long long));
        it++;
        if (strict || shift <= tol) break;
    }
    if (!strict) nearest(XT, npad, t, C, k, labels); /* labels that match the last centres */
    double total = 0.0;
    for (Py_ssize_t i = 0; i < n; i++) total += sum_squares(X + i * t, C + labels[i] * t, t);
    *cost = total;
    *n_iter = it;
    return 0;
}

static int check(Py_buffer *b, Py_ssize_t items, Py_ssize_t itemsize, const char *what)
{
    if (b->len != items * itemsize) {
        PyErr_Format(PyExc_ValueError, "_kmeans: %s has %zd bytes, expected %zd (paper_lib.method.kmeans's layout)",
                     what, b->len, items * itemsize);
        return -1;
    }
    return 0;
}

static PyObject *py_seed(PyObject *self, PyObject *args)
{
    Py_buffer xt, x, draws, ids;
    Py_ssize_t n, npad, k, restarts;
    int t, trials;
    if (!PyArg_ParseTuple(args, "y*y*nninniy*w*", &xt, &x, &n, &npad, &t, &k, &restarts, &trials, &draws, &ids))
        return NULL;
    PyObject *result = NULL;
    const Py_ssize_t per = 1 + (k - 1) * trials;
    double *work = NULL;
    if (n < 1 || t < 1 || k < 1 || trials < 1 || trials > MAX_TRIALS || npad < n || npad % 8 || check(&xt, t * npad, 8, "XT") ||
        check(&x, n * t, 8, "X") || check(&draws, restarts * per, 8, "draws") || check(&ids, restarts * k, 8, "ids")) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "_kmeans.seed: bad sizes");
        goto done;
    }
    work = malloc((size_t)(2 + trials) * npad * sizeof(double));
    if (!work) { PyErr_NoMemory(); goto done; }
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t r = 0; r < restarts; r++)
        seed(xt.buf, x.buf, n, npad, t, k, trials, (const double *)draws.buf + r * per, (long long *)ids.buf + r * k, work);
    Py_END_ALLOW_THREADS
    result = Py_None;
    Py_INCREF(result);
done:
    free(work);
    PyBuffer_Release(&xt); PyBuffer_Release(&x); PyBuffer_Release(&draws); PyBuffer_Release(&ids);
    return result;
}

static PyObject *py_lloyd(PyObject *self, PyObject *args)
{
    Py_buffer xt, x, c, labels, costs, iters, status;
    Py_ssize_t n, npad, k, restarts;
    int t;
    double tol;
    long max_iter;
    if (!PyArg_ParseTuple(args, "y*y*nninndlw*w*w*w*w*", &xt, &x, &n, &npad, &t, &k, &restarts, &tol, &max_iter, &c,
                          &labels, &costs, &iters, &status))
        return NULL;
    PyObject *result = NULL;
    double *work = NULL;
    long long *previous = NULL, *lab = NULL;
    if (n < 1 || t < 1 || k < 1 || max_iter < 1 || npad < n || npad % 8 || check(&xt, t * npad, 8, "XT") ||
        check(&x, n * t, 8, "X") || check(&c, restarts * k * t, 8, "C") || check(&labels, restarts * n, 8, "labels") ||
        check(&costs, restarts, 8, "costs") || check(&iters, restarts, 8, "iterations") ||
        check(&status, restarts, 8, "status")) {
        if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "_kmeans.lloyd: bad sizes");
        goto done;
    }
    work = malloc((size_t)(k * t + k) * sizeof(double));
    previous = malloc((size_t)npad * sizeof(long long));
    lab = malloc((size_t)npad * sizeof(long long));
    if (!work || !previous || !lab) { PyErr_NoMemory(); goto done; }
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t r = 0; r < restarts; r++) {
        long long *s = (long long *)status.buf + r;
        *s = lloyd(xt.buf, x.buf, n, npad, t, k, tol, max_iter, (double *)c.buf + r * k * t, lab,
                   (double *)costs.buf + r, (long long *)iters.buf + r, work, previous);
        if (!*s) memcpy((long long *)labels.buf + r * n, lab, (size_t)n * sizeof(long long));
    }
    Py_END_ALLOW_THREADS
    result = Py_None;
    Py_INCREF(result);
done:
    free(work); free(previous); free(lab);
    PyBuffer_Release(&xt); PyBuffer_Release(&x); PyBuffer_Release(&c); PyBuffer_Release(&labels);
    PyBuffer_Release(&costs); PyBuffer_Release(&iters); PyBuffer_Release(&status);
    return result;
}

static PyMethodDef methods[] = {
    {"seed", py_seed, METH_VARARGS,
     "seed(XT, X, n, npad, t, k, restarts, trials, draws, ids): k-means++ of every restart; ids (restarts, k) "
     "int64 holds each restart's first frame on entry and its k frames on return."},
    {"lloyd", py_lloyd, METH_VARARGS,
     "lloyd(XT, X, n, npad, t, k, restarts, tol, max_iter, C, labels, costs, iterations, status): Lloyd's "
     "iterations of every restart from C (restarts, k, t), in place; status 1 where a cluster went empty."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_kmeans", "k-means++ and Lloyd's iterations, compiled.", -1,
                                    methods};

PyMODINIT_FUNC PyInit__kmeans(void) { return PyModule_Create(&module); }
