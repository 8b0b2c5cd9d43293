/*
 * Exact-mode conflict resolution against aligned regions, compiled (guidance.resolution).
 *
 * cosim_resolve_exact: guidance.resolution.resolve in exact mode from the nominal
 * direction's conflict test (guidance.detection.conflict_fields) and the targets within
 * the look-ahead's reach on; cosim_exact_core: _exact's steps 1 and 2 alone, for K
 * considered targets whose regions are aligned with x, y, z: the collision cones and
 * their own-speed grazing curves (guidance.cones.make_cones, Curves), the curves
 * sampled at M angles, the local maxima of u . n along them refined by one parabolic
 * step (Curves.maxima with one round), each checked against every other cone; then,
 * unless the best feasible maximum is the best of all, the best feasible sample of
 * every curve and the vertices where two curves cross (sign changes of the other cone's
 * function between neighbouring samples, in the cells where u . n could beat the best
 * feasible maximum and come within the tie tolerance of the best feasible sample,
 * refined by Illinois steps); the candidate closest to the nominal direction wins, ties
 * within TIE going to the one closest to the current direction. The same operations in
 * the same order as the numpy code, so the same candidates to rounding: the numpy code
 * is the oracle (tests/cosim/kernel/test_compiled_exact.py holds the two together).
 *
 * It declines (returns 0) where the numpy code is to decide: no candidate clears every
 * whole cone (step 3, the look-ahead-only search), a choice between candidates that
 * rests on rounding (as guidance.single.tie_rests_on_rounding), or more vertices than
 * the workspace holds. Nothing here allocates or keeps state: the caller owns the
 * workspace (it says how large).
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#define EXPORT __attribute__((visibility("default")))
#define INLINE static inline __attribute__((always_inline))
/*
 * The sampling, the feasible-sample search and the core in an AVX2 version too, chosen
 * when the library loads (GCC's function multiversioning, on x86-64 with glibc): wider
 * vectors for the same operations, each correctly rounded and none contracted
 * (-ffp-contract=off), so the same bits as the baseline version.
 */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__GLIBC__)
#define WIDE __attribute__((target_clones("avx2", "default")))
#else
#define WIDE
#endif

static const double PI = 3.14159265358979323846; /* math.pi */

typedef struct {
    int K, B, M;
    double V, w, tol;
    const double *n;
    /* per cone (K rows of 3, or K): inflated semi-axes, qh, target velocity, the rays */
    double *s, *qh, *vt, *c0, *e1, *e2, *cos_a, *sin_a, *cc;
    double *scr; /* step 2's screen, per cone: 1 / s[3], cos_a**2, (cos_a + tol sin_a)**2 */
} Cones;

/* the neighbours of sample i of a closed curve of m samples (neighbours()) */
INLINE int next_of(int i, int m) { return i + 1 < m ? i + 1 : 0; }
INLINE int prev_of(int i, int m) { return i > 0 ? i - 1 : m - 1; }

/* fmax (the other where one is nan) without the library call */
INLINE double max2(double a, double b) { return a > b || isnan(b) ? a : b; }

static double dot3(const double *a, const double *b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Curves._points for the ray at (c, sn) of curve k, branch `lower`: u and valid. */
INLINE int point(const Cones *C, int k, int lower, double c, double sn, double *u) {
    const double *c0 = C->c0 + 3 * k, *e1 = C->e1 + 3 * k, *e2 = C->e2 + 3 * k;
    const double *vt = C->vt + 3 * k;
    double cc = C->cc[k], d[3];
    for (int i = 0; i < 3; i++) d[i] = c0[i] + c * e1[i] + sn * e2[i];
    double a = dot3(d, d), b = dot3(d, vt);
    double sq = sqrt(b * b + a * cc);
    if (C->B == 1) {
        double rho = b <= 0.0 ? (sq - b) / a : cc / (b + sq);
        for (int i = 0; i < 3; i++) u[i] = (vt[i] + rho * d[i]) * C->w;
        return isfinite(rho);
    }
    double sgn = lower ? -1.0 : 1.0;
    double rho = sgn * b <= 0.0 ? (sgn * sq - b) / a : cc / (b + sgn * sq);
    int valid = rho > 0.0 && !(lower && cc >= 0.0);
    double x[3];
    for (int i = 0; i < 3; i++) x[i] = vt[i] + rho * d[i];
    double inv = 1.0 / sqrt(dot3(x, x));
    for (int i = 0; i < 3; i++) u[i] = x[i] * inv;
    return valid;
}

/*
 * `point` of branch 0 for every sample of curve k when no target is as fast as the own
 * UAV (one branch), with f = u . n (-inf where invalid): the same operations, written
 * without branches (the root's two forms share one division) so that the compiler
 * can run several samples at once; the results are the scalar code's to the bit.
 */
WIDE
static void sample_curve(const Cones *C, int k, const double *restrict ct,
                         const double *restrict st, double *restrict U,
                         double *restrict valid, double *restrict f) {
    const double *c0 = C->c0 + 3 * k, *e1 = C->e1 + 3 * k, *e2 = C->e2 + 3 * k;
    const double *vt = C->vt + 3 * k;
    const double c00 = c0[0], c01 = c0[1], c02 = c0[2], e10 = e1[0], e11 = e1[1];
    const double e12 = e1[2], e20 = e2[0], e21 = e2[1], e22 = e2[2];
    const double v0 = vt[0], v1 = vt[1], v2 = vt[2], n0 = C->n[0], n1 = C->n[1];
    const double n2 = C->n[2], cc = C->cc[k], w = C->w;
    for (int i = 0; i < C->M; i++) {
        double c = ct[i], sn = st[i];
        double d0 = c00 + c * e10 + sn * e20, d1 = c01 + c * e11 + sn * e21;
        double d2 = c02 + c * e12 + sn * e22;
        double a = d0 * d0 + d1 * d1 + d2 * d2, b = d0 * v0 + d1 * v1 + d2 * v2;
        double sq = sqrt(b * b + a * cc);
        double rho = (b <= 0.0 ? sq - b : cc) / (b <= 0.0 ? a : b + sq);
        double u0 = (v0 + rho * d0) * w, u1 = (v1 + rho * d1) * w, u2 = (v2 + rho * d2) * w;
        U[3 * i] = u0, U[3 * i + 1] = u1, U[3 * i + 2] = u2;
        double ok = fabs(rho) <= DBL_MAX ? 1.0 : 0.0; /* isfinite */
        valid[i] = ok;
        double fx = u0 * n0 + u1 * n1 + u2 * n2;
        f[i] = ok != 0.0 ? fx : -INFINITY;
    }
}

/* cone_function of the own direction u (velocity V u) against cone j. */
static double kappa(const Cones *C, int j, const double *u) {
    const double *vt = C->vt + 3 * j, *s = C->s + 3 * j;
    double rel[3];
    for (int i = 0; i < 3; i++) rel[i] = (C->V * u[i] - vt[i]) / s[i];
    double nr = sqrt(dot3(rel, rel));
    double cos_t = nr > 0.0 ? -dot3(rel, C->qh + 3 * j) / nr : -1.0;
    return (cos_t - C->cos_a[j]) / C->sin_a[j];
}

/* verify: u (on curve `own` by construction) outside every other cone (inflated). */
static int feasible(const Cones *C, int own, const double *u) {
    for (int j = 0; j < C->K; j++)
        if (j != own && !(kappa(C, j, u) <= C->tol)) return 0;
    return 1;
}

/*
 * pick_closest over the candidates sel[0..L) (rows of U, 3 each): the largest u . n,
 * ties within `tie` to the largest u . cur. Returns the index into sel, or -1 when the
 * choice rests on rounding (guidance.single.tie_rests_on_rounding).
 */
static int pick(const double *U, const int *sel, int L, const double *n, const double *cur,
                double tie, double eps, double apart) {
    if (L == 1) return 0;
    double fmax = -INFINITY;
    for (int a = 0; a < L; a++) {
        double f = dot3(U + 3 * sel[a], n);
        if (f > fmax) fmax = f;
    }
    double top = fmax - tie;
    int best = -1;
    double cbest = -INFINITY, csure = -INFINITY;
    for (int a = 0; a < L; a++) {
        const double *u = U + 3 * sel[a];
        double f = dot3(u, n), c = dot3(u, cur);
        if (f >= top) {
            if (best < 0 || c > cbest) best = a, cbest = c;
        }
        if (f >= top + eps && c > csure) csure = c;
    }
    /* rows that could win under rounding: all within `apart` of the first of them */
    const double *first = 0;
    for (int a = 0; a < L; a++) {
        const double *u = U + 3 * sel[a];
        if (dot3(u, n) >= top - eps && dot3(u, cur) >= csure - eps) {
            if (!first) {
                first = u;
                continue;
            }
            for (int i = 0; i < 3; i++)
                if (fabs(u[i] - first[i]) > apart) return -1;
        }
    }
    return best;
}

/*
 * Step 2's rows, filled on first use. The screen first, without divisions or roots:
 * with rel the relative velocity scaled by the semi-axes, d = -rel . qh and
 * nn = rel . rel, a sample is inside cone j (kappa > 0) when d |d| > cos_a**2 nn, and
 * beyond the feasibility tolerance (kappa > tol) when d |d| > (cos_a + tol sin_a)**2 nn.
 * Where either side wins by more than 1e-12 nn (a hundred times what rounding in these
 * sums can reach) the sign and the tolerance test are the exact kappa's, and the entry
 * is -inf or +inf for them; elsewhere, and at the ends of a vertex's bracket, it is the
 * exact kappa (`kappa`: the numpy code's operations). An entry's state is one byte
 * (whether it is known, and which of the three it is), the exact values kept beside:
 * the search reads few entries of the S x K, scattered, and bytes keep them in cache.
 */
enum { NOT_YET, OUTSIDE, BEYOND, EXACT }; /* an entry's state */

typedef struct {
    const Cones *C;
    int8_t *state; /* S x K: NOT_YET, or the screen's answer: -inf, +inf, or kap holds it */
    double *kap;   /* S x K, only the EXACT entries written or read (a compact hot set) */
    int32_t *nbad; /* S counts of cones beyond the tolerance, -1 until computed */
    int8_t *many;  /* S flags (`two_bad`), -1 until computed */
    const double *U;
    int per_curve; /* B M samples */
} Rows;

INLINE double screened(const Cones *C, int j, const double *u) {
    const double *sc = C->scr + 5 * j, *vt = C->vt + 3 * j, *qh = C->qh + 3 * j;
    double r0 = (C->V * u[0] - vt[0]) * sc[0], r1 = (C->V * u[1] - vt[1]) * sc[1];
    double r2 = (C->V * u[2] - vt[2]) * sc[2];
    double d = -(r0 * qh[0] + r1 * qh[1] + r2 * qh[2]);
    double nn = r0 * r0 + r1 * r1 + r2 * r2, dd = d * fabs(d), band = 1e-12 * nn;
    if (dd - sc[3] * nn < -band) return -INFINITY;
    if (dd - sc[4] * nn > band) return INFINITY;
    return kappa(C, j, u);
}

/* entry j of (valid) sample x's row, x on curve k: 0 for k, as the numpy code sets it */
INLINE double entry(const Rows *R, int x, int k, int j) {
    if (j == k) return 0.0;
    const int64_t at = (int64_t)x * R->C->K + j;
    int8_t *st = R->state + at;
    if (*st == NOT_YET) {
        double e = screened(R->C, j, R->U + 3 * x);
        if (e == -INFINITY) {
            *st = OUTSIDE;
        } else if (e == INFINITY) {
            *st = BEYOND;
        } else {
            *st = EXACT;
            R->kap[at] = e;
        }
        return e;
    }
    return *st == OUTSIDE ? -INFINITY : *st == BEYOND ? INFINITY : R->kap[at];
}

/* how many cones (valid) sample x of curve k is beyond the tolerance of */
static int bad_count(const Rows *R, int x, int k) {
    if (R->nbad[x] < 0) {
        int cnt = 0;
        for (int j = 0; j < R->C->K; j++) cnt += entry(R, x, k, j) > R->C->tol;
        R->nbad[x] = cnt;
    }
    return R->nbad[x];
}

/*
 * Whether (valid) sample x of curve k is beyond the tolerance of two cones or more:
 * then no sign change at x can make a vertex there (the numpy code asks that no other
 * cone be violated at one end of the cell). The test starts with the two cones found
 * last on this curve (`hint`) and stops at the second violated one.
 */
INLINE int two_bad(const Rows *R, int x, int k, int *hint) {
    int8_t *m = R->many + x;
    if (*m < 0) {
        const int K = R->C->K;
        int cnt = 0;
        if (R->nbad[x] >= 0) {
            cnt = R->nbad[x];
        } else {
            for (int h = 0; h < 2 && cnt < 2; h++)
                cnt += hint[h] >= 0 && entry(R, x, k, hint[h]) > R->C->tol;
            for (int j = 0; j < K && cnt < 2; j++) {
                if (j == hint[0] || j == hint[1] || !(entry(R, x, k, j) > R->C->tol)) continue;
                cnt++;
                hint[1] = hint[0], hint[0] = j;
            }
        }
        *m = cnt >= 2;
    }
    return *m;
}

/*
 * The numpy code's best feasible sample of curve k (both branches): the first of the
 * largest u . n among the valid samples beyond no other cone's tolerance, or -1.
 * Samples that cannot beat the best feasible one so far are passed over, and each test
 * starts with the cone that made the previous sample infeasible (neighbouring samples
 * mostly lie in the same cone), so an infeasible sample costs about one entry.
 */
WIDE
static int feasible_sample(const Rows *R, int k, const double *f, const double *valid) {
    int top = -1, first = 0;
    const int K = R->C->K, base = k * R->per_curve;
    for (int x = base; x < base + R->per_curve; x++) {
        if (valid[x] == 0.0 || !isfinite(f[x]) || (top >= 0 && !(f[x] > f[top]))) continue;
        int ok = 1;
        if (R->nbad[x] >= 0) {
            ok = R->nbad[x] == 0;
        } else {
            for (int a = 0; a < K && ok; a++) {
                int j = first + a < K ? first + a : first + a - K;
                if (entry(R, x, k, j) > R->C->tol) ok = 0, first = j;
            }
        }
        if (ok) top = x;
    }
    return top;
}

enum {
    IN_V, IN_N, IN_CUR = 4, IN_INFLATE = 7, IN_TOL, IN_TIE, IN_STEPS, IN_ACTIVE, IN_SLACK,
    IN_CURVATURE, IN_ROUNDING, IN_APART, IN_D_ROUNDING, IN_M_MIN, IN_M_MAX, IN_M_RATIO,
    IN_P, IN_LOOK = IN_P + 3, IN_ROWS
};

/* The number of IN_* slots before the rows (the binding checks it). */
EXPORT int cosim_exact_header(void) { return IN_ROWS; }

INLINE int pow2(int m) { return m > 0 && (m & (m - 1)) == 0; }

/*
 * cos and sin of the angles i 2 pi / M, i < M, into out[0, M) and out[M, 2 M): the
 * samples of every grazing curve. The caller computes them once for IN_M_MAX samples
 * and passes them to every call (`circle`); a power of two M <= IN_M_MAX then reads
 * every (IN_M_MAX / M)-th of them, the same bits as its own angles, as the product of
 * an integer and 2 pi over a power of two rounds once either way.
 */
EXPORT void cosim_circle(int M, double *out) {
    const double h = 2.0 * PI / M;
    for (int i = 0; i < M; i++) out[i] = cos(i * h), out[M + i] = sin(i * h);
}

/* Workspace (doubles) of the core for K cones of M samples each (two branches at most). */
static int64_t core_size(int64_t K, int64_t M) {
    int64_t S = K * 2 * M; /* samples */
    int64_t cand = S + 2 * S + K;
    return 27 * K + S * (7 + K) + S * 8 + S * 13 + cand * 5 + cand + 2 * M + (S * K + 7) / 8;
}

/*
 * _exact's steps 1 and 2 for K considered cones: r, vt, sm their rows (sm the margined
 * semi-axes, inflated here as make_cones' callers do), `in` the IN_* slots. Writes u[3]
 * and act[K] (1 for the active cones: the own curve, the vertex's other cone, and every
 * cone with |kappa| <= active there). Returns 1 when decided, 0 when declined.
 */
WIDE
static int exact_core(int K, int M, const double *in, const double *circle, const double *r,
                      const double *vt, const double *sm, double *work, double *u_out,
                      double *act) {
    Cones C;
    C.K = K;
    C.M = M;
    C.V = in[IN_V];
    C.n = in + IN_N;
    const double *cur = in + IN_CUR;
    const double inflate = in[IN_INFLATE], tie = in[IN_TIE], active = in[IN_ACTIVE];
    const double slack = in[IN_SLACK], curvature = in[IN_CURVATURE];
    C.tol = in[IN_TOL];
    C.w = 1.0 / C.V;
    const int steps = (int)in[IN_STEPS];
    double *p = work;
    C.s = p, p += 3 * K;
    C.qh = p, p += 3 * K;
    C.vt = p, p += 3 * K;
    C.c0 = p, p += 3 * K;
    C.e1 = p, p += 3 * K;
    C.e2 = p, p += 3 * K;
    C.cos_a = p, p += K;
    C.sin_a = p, p += K;
    C.cc = p, p += K;
    /* make_cones and Curves.__init__ */
    int B = 1;
    const double factor = 1.0 + inflate;
    for (int k = 0; k < K; k++) {
        double q[3], *s = C.s + 3 * k, *qh = C.qh + 3 * k;
        for (int i = 0; i < 3; i++) {
            s[i] = sm[3 * k + i] * factor;
            q[i] = r[3 * k + i] / s[i];
            C.vt[3 * k + i] = vt[3 * k + i];
        }
        double nq = sqrt(dot3(q, q));
        for (int i = 0; i < 3; i++) qh[i] = q[i] / nq;
        double sin_a = 1.0 / nq;
        double cos_a = sqrt(fmax(0.0, (nq - 1.0) * (nq + 1.0))) / nq;
        int j = 0; /* numpy.argmin of |qh|: the first smallest */
        for (int i = 1; i < 3; i++)
            if (fabs(qh[i]) < fabs(qh[j])) j = i;
        double e1[3], e2[3];
        for (int i = 0; i < 3; i++) e1[i] = (i == j ? 1.0 : 0.0) - qh[j] * qh[i];
        double ne = sqrt(dot3(e1, e1));
        for (int i = 0; i < 3; i++) e1[i] /= ne;
        e2[0] = qh[1] * e1[2] - qh[2] * e1[1];
        e2[1] = qh[2] * e1[0] - qh[0] * e1[2];
        e2[2] = qh[0] * e1[1] - qh[1] * e1[0];
        for (int i = 0; i < 3; i++) {
            C.c0[3 * k + i] = -cos_a * qh[i] * s[i];
            C.e1[3 * k + i] = sin_a * e1[i] * s[i];
            C.e2[3 * k + i] = sin_a * e2[i] * s[i];
        }
        C.cos_a[k] = cos_a;
        C.sin_a[k] = sin_a;
        C.cc[k] = C.V * C.V - dot3(C.vt + 3 * k, C.vt + 3 * k);
        if (!(C.cc[k] > 0.0)) B = 2;
    }
    C.B = B;
    const int S = K * B * M; /* samples, curve (k, b) at [(k B + b) M, +M) */
    double *U = p;
    p += 3 * S;
    double *f = p;
    p += S;
    double *valid = p;
    p += S;
    int32_t *nbad = (int32_t *)p; /* S ints in S doubles */
    p += S;
    double *sd = p;
    p += S;
    double *kap = p; /* S x K */
    p += (int64_t)S * K;
    p += S; /* spare */
    const double h = 2.0 * PI / M;
    /* Curves.sample and f = u . n, the angles' cosines and sines once (`circle`) */
    double *ct = p, *st = p + M;
    p += 2 * M;
    const int mm = (int)in[IN_M_MAX];
    if (circle && pow2(M) && pow2(mm) && M <= mm) { /* i h = (i mm / M) (2 pi / mm) exactly */
        const int every = mm / M;
        for (int i = 0; i < M; i++) ct[i] = circle[i * every], st[i] = circle[mm + i * every];
    } else {
        for (int i = 0; i < M; i++) ct[i] = cos(i * h), st[i] = sin(i * h);
    }
    for (int k = 0; k < K; k++) {
        if (B == 1) {
            sample_curve(&C, k, ct, st, U + 3 * k * M, valid + k * M, f + k * M);
            continue;
        }
        for (int b = 0; b < B; b++)
            for (int i = 0; i < M; i++) {
                int x = (k * B + b) * M + i;
                valid[x] = point(&C, k, b == 1, ct[i], st[i], U + 3 * x);
                f[x] = valid[x] != 0.0 ? dot3(U + 3 * x, C.n) : -INFINITY;
            }
    }
    /* step 1: the local maxima of every curve, one parabolic step each */
    double *mx = p; /* per maximum: k, b, f, u[3], ok */
    int L = 0;
    p += 7 * (S / 2 + 1);
    for (int k = 0; k < K; k++)
        for (int b = 0; b < B; b++) {
            int base = (k * B + b) * M;
            for (int i = 0; i < M; i++) {
                int x = base + i;
                double fl = f[base + prev_of(i, M)], fc = f[x], fr = f[base + next_of(i, M)];
                if (!(valid[x] != 0.0 && fc >= fl && fc > fr)) continue;
                double den = fl - 2.0 * fc + fr;
                double delta = 0.5 * (fl - fr) / den;
                if (!(den < 0.0 && fabs(delta) <= 0.5)) delta = 0.0;
                double xs = i * h + delta * h, uu[3];
                int vv = point(&C, k, b == 1, cos(xs), sin(xs), uu);
                double ff = vv ? dot3(uu, C.n) : -INFINITY;
                double *m = mx + 7 * L++;
                m[0] = k, m[1] = b;
                if (ff > fc) {
                    m[2] = ff;
                    for (int t = 0; t < 3; t++) m[3 + t] = uu[t];
                } else {
                    m[2] = fc;
                    for (int t = 0; t < 3; t++) m[3 + t] = U[3 * x + t];
                }
                m[6] = K == 1 ? 1.0 : feasible(&C, k, m + 3);
            }
        }
    /* the candidates, in the numpy code's order: rows of (u[3], k, j) */
    double *cu = p;
    const int cap = S + 2 * S + K;
    p += 3 * cap;
    double *ck = p;
    p += cap;
    double *cj = p;
    p += cap;
    int *sel = (int *)p; /* cap ints fit in cap doubles */
    p += cap;
    int nc = 0;
    double best_f = -INFINITY, all_f = -INFINITY;
    int any_ok = 0;
    for (int a = 0; a < L; a++) {
        double *m = mx + 7 * a;
        if (m[2] > all_f) all_f = m[2];
        if (m[6] != 0.0) {
            any_ok = 1;
            if (m[2] > best_f) best_f = m[2];
            for (int t = 0; t < 3; t++) cu[3 * nc + t] = m[3 + t];
            ck[nc] = m[0], cj[nc] = -1.0;
            sel[nc] = nc;
            nc++;
        }
    }
    int n_sel = nc;
    if (!(any_ok && best_f >= all_f - slack)) {
        /* step 2. The rows of the numpy code's kappa matrix (every sample against every
         * other cone) are filled on first use only: the entries at the ends of the
         * cells where u . n could beat the best feasible maximum (`entry`), the count
         * of cones a sample is beyond the tolerance of where a sign change asks for it
         * (`bad_count`), and what the search for each curve's best feasible sample
         * tests (`feasible_sample`), each on its first use. */
        int8_t *many = (int8_t *)p; /* S bytes in S doubles */
        p += S;
        int8_t *state = (int8_t *)p; /* S K bytes in (S K + 7) / 8 doubles */
        p += ((int64_t)S * K + 7) / 8;
        memset(state, NOT_YET, (size_t)S * K);
        memset(nbad, 0xff, sizeof(int32_t) * S); /* all bits set: -1 */
        memset(many, 0xff, (size_t)S);
        C.scr = p; /* per cone: 1 / s[3], cos_a**2, (cos_a + tol sin_a)**2 */
        p += 5 * K;
        for (int j = 0; j < K; j++) {
            for (int i = 0; i < 3; i++) C.scr[5 * j + i] = 1.0 / C.s[3 * j + i];
            double lim = C.cos_a[j] + C.tol * C.sin_a[j];
            C.scr[5 * j + 3] = C.cos_a[j] * C.cos_a[j];
            C.scr[5 * j + 4] = lim * lim;
        }
        Rows R = {&C, state, kap, nbad, many, U, B * M};
        for (int c = 0; c < K * B; c++) {
            int base = c * M;
            for (int i = 0; i < M; i++) {
                double v =
                    fabs(f[base + prev_of(i, M)] - 2.0 * f[base + i] + f[base + next_of(i, M)]);
                sd[base + i] = isfinite(v) ? v : INFINITY;
            }
        }
        /* the best feasible sample of every curve (both branches, first of the best):
         * candidates after the vertices, and a floor for the cells searched: a vertex
         * in a cell whose u . n cannot come within the tie tolerance of the best of
         * them can neither win nor tie */
        double *tops = p, floor = best_f, top_f = -INFINITY;
        p += K;
        for (int k = 0; k < K; k++) {
            int top = feasible_sample(&R, k, f, valid);
            tops[k] = top;
            if (top >= 0 && f[top] > top_f) top_f = f[top];
        }
        if (top_f - tie - 2.0 * in[IN_ROUNDING] > floor) floor = top_f - tie - 2.0 * in[IN_ROUNDING];
        /* vertices: (k, b, i, j) in numpy.nonzero's order, then their Illinois steps */
        double *va = cu + 3 * nc; /* the bracket ends a, written at nc.., b after them */
        int nv = 0;
        int *vk = (int *)p, *vb = vk + S, *vi = vb + S, *vj = vi + S;
        p += 2 * S;
        for (int k = 0; k < K && nv >= 0; k++)
            for (int b = 0; b < B && nv >= 0; b++) {
                int base = (k * B + b) * M, hint[2] = {-1, -1};
                for (int i = 0; i < M && nv >= 0; i++) {
                    int x = base + i, y = base + next_of(i, M);
                    if (valid[x] == 0.0 || valid[y] == 0.0) continue;
                    double bound = max2(f[x], f[y]) + curvature * max2(sd[x], sd[y]) + slack;
                    if (!(bound > floor)) continue;
                    if (two_bad(&R, x, k, hint) && two_bad(&R, y, k, hint)) continue;
                    for (int j = k + 1; j < K; j++) {
                        double kx = entry(&R, x, k, j), ky = entry(&R, y, k, j);
                        if ((kx > 0.0) == (ky > 0.0)) continue;
                        int bx = kx > C.tol, by = ky > C.tol;
                        if (!(bad_count(&R, x, k) - bx == 0 || bad_count(&R, y, k) - by == 0))
                            continue;
                        if (nv == S) {
                            nv = -1;
                            break;
                        }
                        vk[nv] = k, vb[nv] = b, vi[nv] = i, vj[nv] = j;
                        nv++;
                    }
                }
            }
        if (nv < 0) return 0; /* more vertices than the workspace holds */
        double *vbu = va + 3 * nv;
        for (int v = 0; v < nv; v++) {
            int k = vk[v], b = vb[v], i = vi[v], j = vj[v];
            int x = (k * B + b) * M + i, y = (k * B + b) * M + next_of(i, M);
            double a = i * h, bb = a + h;
            double ga = entry(&R, x, k, j), gb = entry(&R, y, k, j);
            if (isinf(ga)) ga = kappa(&C, j, U + 3 * x); /* screened: the exact value */
            if (isinf(gb)) gb = kappa(&C, j, U + 3 * y);
            double ua[3], ub[3];
            for (int t = 0; t < 3; t++) ua[t] = U[3 * x + t], ub[t] = U[3 * y + t];
            for (int it = 0; it < steps; it++) {
                double xs = (a * gb - bb * ga) / (gb - ga);
                if (!(xs > fmin(a, bb) && xs < fmax(a, bb))) xs = 0.5 * (a + bb);
                double ux[3];
                int vx = point(&C, k, b == 1, cos(xs), sin(xs), ux);
                double gx = vx ? kappa(&C, j, ux) : NAN;
                if (!isfinite(gx)) continue;
                if ((gx > 0.0) != (gb > 0.0)) {
                    a = bb, ga = gb;
                    for (int t = 0; t < 3; t++) ua[t] = ub[t];
                } else {
                    ga = 0.5 * ga;
                }
                bb = xs, gb = gx;
                for (int t = 0; t < 3; t++) ub[t] = ux[t];
            }
            for (int t = 0; t < 3; t++) va[3 * v + t] = ua[t], vbu[3 * v + t] = ub[t];
        }
        for (int v = 0; v < 2 * nv; v++) {
            ck[nc + v] = vk[v % nv], cj[nc + v] = vj[v % nv];
        }
        nc += 2 * nv;
        for (int k = 0; k < K; k++) {
            int top = (int)tops[k];
            if (top < 0) continue;
            for (int t = 0; t < 3; t++) cu[3 * nc + t] = U[3 * top + t];
            ck[nc] = k, cj[nc] = -1.0;
            nc++;
        }
        n_sel = 0;
        for (int c = 0; c < nc; c++)
            if (K == 1 || feasible(&C, (int)ck[c], cu + 3 * c)) sel[n_sel++] = c;
        if (n_sel == 0) return 0; /* step 3: the numpy code's look-ahead-only search */
    }
    int a = pick(cu, sel, n_sel, C.n, cur, tie, in[IN_ROUNDING], in[IN_APART]);
    if (a < 0) return 0;
    int c = sel[a];
    const double *u = cu + 3 * c;
    for (int t = 0; t < 3; t++) u_out[t] = u[t];
    int own = (int)ck[c], other = (int)cj[c];
    for (int j = 0; j < K; j++) {
        double kj = j == own || K == 1 ? 0.0 : kappa(&C, j, u);
        act[j] = (fabs(kj) <= active || j == other) ? 1.0 : 0.0;
    }
    return 1;
}

/*
 * _exact's steps 1 and 2 alone (guidance.single.exact_one's curve search, for one
 * target): `in` the IN_* slots (IN_P and IN_LOOK unused), rows r[3K], vt[3K], sm[3K]
 * after them, M the samples per curve, `circle` cosim_circle's IN_M_MAX angles (or
 * NULL). out: u[3], act[K]. Returns 1 when decided, 0 when declined, -W when the
 * workspace must hold W doubles.
 */
EXPORT int64_t cosim_exact_core(int K, int M, const double *in, const double *circle,
                                double *work, int64_t work_len, double *out) {
    if (K < 1 || M < 3) return 0;
    int64_t need = core_size(K, M);
    if (work_len < need) return -need;
    const double *r = in + IN_ROWS;
    return exact_core(K, M, in, circle, r, r + 3 * K, r + 6 * K, work, out, out + 3);
}

/* guidance.detection.conflict_fields: C (< 0 inside), hit, t_entry, t_exit (the step
 * loop's guard, stepper.c, calls it too: hidden, not exported). */
void cosim_conflict_fields(const double *r, const double *v, const double *m, double look,
                           double rounding, double *C_out, int *hit, double *t1_out,
                           double *t2_out) {
    double A = v[0] * v[0] * m[0] + v[1] * v[1] * m[1] + v[2] * v[2] * m[2];
    double B = v[0] * r[0] * m[0] + v[1] * r[1] * m[1] + v[2] * r[2] * m[2];
    double C = r[0] * r[0] * m[0] + r[1] * r[1] * m[1] + r[2] * r[2] * m[2] - 1.0;
    double D = B * B - A * C;
    double Dz = fabs(D) <= rounding * (B * B + fabs(A * C)) ? 0.0 : D;
    double t1, t2; /* _roots_scalar */
    if (A == 0.0) {
        t1 = C < 0.0 ? -INFINITY : NAN;
        t2 = C < 0.0 ? INFINITY : NAN;
    } else if (Dz < 0.0) {
        t1 = t2 = NAN;
    } else {
        double q = -(B + copysign(sqrt(Dz), B));
        if (q == 0.0) {
            t1 = t2 = 0.0;
        } else {
            double a = q / A, b = C / q;
            t1 = a <= b ? a : b;
            t2 = a <= b ? b : a;
        }
    }
    int crossing = (A > 0.0 && Dz > 0.0) || (A == 0.0 && C < 0.0);
    *hit = crossing && t2 > 0.0 && t1 <= look;
    *C_out = C;
    *t1_out = t1;
    *t2_out = t2;
}

/* The look-ahead's reach test of a target (r = p_own - p_t, w its velocity, s its margined
 * semi-axes): some direction of the own UAV at speed V can meet the region within look. */
static int within_reach(const double *r, const double *w, const double *s, double V,
                        double look) {
    if (!isfinite(look)) return 1;
    double gap = sqrt(dot3(r, r)) - fmax(fmax(s[0], s[1]), s[2]);
    double reach = (V + sqrt(dot3(w, w))) * look;
    return gap <= reach;
}

/* guidance.single.samples_for_rows: more samples for elongated ellipsoids. */
static int samples_for(const double *s, int K, const double *in) {
    double ratio = -INFINITY;
    for (int k = 0; k < K; k++) {
        const double *a = s + 3 * k;
        double hi = fmax(fmax(a[0], a[1]), a[2]), lo = fmin(fmin(a[0], a[1]), a[2]);
        if (hi / lo > ratio) ratio = hi / lo;
    }
    int m = (int)in[IN_M_MIN];
    while (m < in[IN_M_MAX] && m < in[IN_M_RATIO] * ratio) m *= 2;
    return m;
}

/*
 * guidance.single.one_target for the one target in conflict on the nominal line (the
 * step loop's guard, stepper.c): its reach and speed tests, then exact_one's curve
 * search. `in` holds the IN_* slots with IN_V and IN_N set and room for one target's rows
 * after them; cur is the unit current direction, r = p_own - p_t, vt and sm (margined)
 * the target's rows, look the look-ahead. Writes u[3] and returns 1 when decided; 0 when
 * one_target would return None (out of reach, a target as fast as the own UAV or
 * faster, no discrete maximum, a tie resting on rounding), -W when the workspace must
 * hold W doubles: then Python decides.
 */
int64_t cosim_one_target(double *in, const double *circle, double *work, int64_t work_len,
                         double look, const double *cur, const double *r, const double *vt,
                         const double *sm, double *u) {
    const double V = in[IN_V];
    if (!within_reach(r, vt, sm, V, look)) return 0;
    if (!(V * V - dot3(vt, vt) > 0.0)) return 0;
    double *rows = in + IN_ROWS;
    for (int i = 0; i < 3; i++) {
        in[IN_CUR + i] = cur[i];
        rows[i] = r[i];
        rows[3 + i] = vt[i];
        rows[6 + i] = sm[i];
    }
    int M = samples_for(sm, 1, in);
    if (work_len < core_size(1, M)) return -core_size(1, M);
    double act[1];
    return exact_core(1, M, in, circle, rows, rows + 3, rows + 6, work, u, act);
}

/*
 * guidance.resolution.resolve in exact mode for N targets with aligned regions, from
 * the nominal direction's conflict test on: `in` holds the IN_* slots (IN_P the own
 * position, IN_LOOK the look-ahead) and the rows P[3N], VT[3N], S[3N] (S margined);
 * `circle` as cosim_exact_core's. out: u[3], then t_entry[N] (nan where the line does
 * not leave the region in the future), conflicting[N] (the conflicts by entry time, stable, -1 after the last),
 * considered[N] and active[N] (1 or 0). Returns 1 for "clear" (no conflict on the
 * nominal direction), 2 for an answer on the boundary of the feasible set, 0 where the
 * numpy code is to decide (the own UAV inside a margin, no considered target, the
 * look-ahead-only search, a tie-break resting on rounding), and -W when the workspace
 * must hold W doubles (call again with it).
 */
EXPORT int64_t cosim_resolve_exact(int N, const double *in, const double *circle, double *work,
                                   int64_t work_len, double *out) {
    if (N < 1) return 0;
    const double V = in[IN_V], *n = in + IN_N, *p = in + IN_P, look = in[IN_LOOK];
    const double *P = in + IN_ROWS, *VT = P + 3 * N, *S = P + 6 * N;
    double *t_entry = out + 3, *conflicting = t_entry + N, *considered = conflicting + N;
    double *active = considered + N;
    if (work_len < 10 * (int64_t)N) return -10 * (int64_t)N;
    for (int i = 0; i < 3 * N; i++)
        if (!(S[i] >= 1e-100)) return 0; /* 1 / s**2 would overflow: the numpy code */
    double *r = work, *vt = r + 3 * N, *sm = vt + 3 * N, *key = sm + 3 * N;
    int nhit = 0, inside = 0;
    for (int k = 0; k < N; k++) {
        double rk[3], v[3], m[3], C, t1, t2;
        int hit;
        for (int i = 0; i < 3; i++) {
            rk[i] = p[i] - P[3 * k + i];
            v[i] = V * n[i] - VT[3 * k + i];
            m[i] = 1.0 / (S[3 * k + i] * S[3 * k + i]);
        }
        cosim_conflict_fields(rk, v, m, look, in[IN_D_ROUNDING], &C, &hit, &t1, &t2);
        t_entry[k] = t2 > 0.0 ? t1 : NAN;
        inside |= C < 0.0;
        if (hit) { /* insertion by entry time, stable (numpy's argsort kind="stable") */
            int a = nhit++;
            while (a > 0 && key[a - 1] > t1) {
                key[a] = key[a - 1];
                conflicting[a] = conflicting[a - 1];
                a--;
            }
            key[a] = t1;
            conflicting[a] = k;
        }
        for (int i = 0; i < 3; i++) r[3 * k + i] = rk[i];
    }
    for (int a = nhit; a < N; a++) conflicting[a] = -1.0;
    for (int k = 0; k < N; k++) considered[k] = active[k] = 0.0;
    if (nhit == 0) {
        for (int i = 0; i < 3; i++) out[i] = n[i];
        return 1;
    }
    if (inside) return 0; /* _recover or _escape */
    /* the targets within reach of the look-ahead in some direction, gathered */
    int K = 0;
    double *idx = key;
    for (int k = 0; k < N; k++) {
        const double *w = VT + 3 * k, *s = S + 3 * k;
        double rk[3] = {r[3 * k], r[3 * k + 1], r[3 * k + 2]};
        if (!within_reach(rk, w, s, V, look)) continue;
        for (int i = 0; i < 3; i++) {
            r[3 * K + i] = rk[i];
            vt[3 * K + i] = w[i];
            sm[3 * K + i] = s[i];
        }
        idx[K++] = k;
        considered[k] = 1.0;
    }
    if (K == 0) return 0;
    int M = samples_for(sm, K, in);
    int64_t need = 10 * (int64_t)N + K + core_size(K, M);
    if (work_len < need) return -need;
    double *act = work + 10 * (int64_t)N;
    if (!exact_core(K, M, in, circle, r, vt, sm, act + K, out, act)) return 0;
    for (int a = 0; a < K; a++) active[(int)idx[a]] = act[a];
    return 2;
}

/*
 * cosim_resolve_exact on the step loop's roles (its guard, stepper.c): `in` holds the
 * IN_* slots with IN_V and IN_N set and room for N targets' rows; cur is the unit current
 * direction, y the own role (its position first), yt the targets' roles (6 each:
 * position, velocity; a position taken as p + v * 0.0 with `dead_reckon`, as the data
 * link extrapolates it by 0 s) of which the N in `slots` are resolved, sm their
 * margined semi-axes (3 each, in the order of `slots`). Returns as
 * cosim_resolve_exact, whose inputs these are as guidance.single.plain_arguments gives
 * them to it.
 */
int64_t cosim_guard_resolve(double *in, const double *circle, double *work, int64_t work_len,
                            int N, double look, const double *cur, const double *y,
                            const double *yt, const int64_t *slots, int dead_reckon,
                            const double *sm, double *out) {
    double *P = in + IN_ROWS, *VT = P + 3 * N, *S = P + 6 * N;
    for (int i = 0; i < 3; i++) {
        in[IN_CUR + i] = cur[i];
        in[IN_P + i] = y[i];
    }
    in[IN_LOOK] = look;
    for (int k = 0; k < N; k++) {
        const double *tg = yt + 6 * slots[k];
        for (int i = 0; i < 3; i++) {
            P[3 * k + i] = dead_reckon ? tg[i] + tg[3 + i] * 0.0 : tg[i];
            VT[3 * k + i] = tg[3 + i];
            S[3 * k + i] = sm[3 * k + i];
        }
    }
    return cosim_resolve_exact(N, in, circle, work, work_len, out);
}
