"""First-order small-deformation theory of an initially spherical capsule in
simple shear, with a viscosity ratio lambda between inside and outside.

The closed forms used by the validation scripts, and derive(), which
obtains them from scratch (sympy): Lamb's solution for the l = 2 spheroidal
modes inside (viscosity lambda eta) and outside (eta), the linearised
membrane (shear modulus G, area modulus K) loaded by the displacement
xi = a [A Y n + B grad_s Y], Y = n.T.n, and the kinematic condition in the
frame that turns with the vorticity (the Jaumann rate of the amplitudes).
The steady solution of (Q - R) X = c_E E, R the rotation of the amplitudes
by the vorticity, is expanded to first order in gammaDot:

    D = k Ca,  k = 5 (1 + 3K/G)/(8K/G)               (Barthes-Biesel &
        Rallison 1981: 25/12 for neo-Hookean, K = 3G; (5/4)(2 + 3C)/(1 + 2C)
        for Skalak, K = (1 + 2C) G), independent of lambda;
    theta = pi/4 - c Ca,
        c = (69K^2 lam + 96K^2 + 63K lam + 72K + 26 lam + 24)/(32K(3K + 1))
        (K in units of G), which is (209 lam + 276)/240 for neo-Hookean;

    N1 = phi eta gammaDot n1 Ca + O(Ca^3),  n1 = 5 (6K + 1)/(2K)
        (95/6 for neo-Hookean), independent of lambda: the first normal
        stress difference of a dilute suspension, from the stresslet
        S = -int x f dA + (lambda - 1) eta int (u n + n u) dA of the steady
        shape, whose l = 2 modes lag the turning flow (the part of S along
        (1 0 0)(1 0 0) - (0 1 0)(0 1 0)) by the same rotation as theta;

with Ca = eta gammaDot a/G.  The same machinery with a surface tension
instead of the membrane (f = -4 sigma A Y n, no tangential memory) gives the
drop's relaxation time (2 lam + 3)(19 lam + 16)/(40 (lam + 1)) eta a/sigma
and hence Chaffey & Brenner's (1967) inclination, Taylor's (1932) stresslet
(20/3) pi eta a^3 E (5 lam + 2)/(5 (lam + 1)) and Schowalter, Chaffey &
Brenner's (1968) N1 = phi eta gammaDot Ca (19 lam + 16)^2/(40 (lam + 1)^2):
derive() checks these known results, which is what makes the capsule's c
and n1 trustworthy.  N2 is not given: at this order it also takes the
second-order shape (the membrane's nonlinear response, E.E terms), which the
linear modes here do not hold.
"""


import math


def mode_stresslet(fr, ft, ur, ut, lam, pi=math.pi):
    """The stresslet S = -int sym(x f) dA + (lam - 1) eta int (u n + n u) dA
    on the unit sphere of a load f = fr Y n + ft grad_s Y and a velocity
    u = ur Y n + ut grad_s Y (Y = n.T.n), as a multiple of T: int sym(n Y n)
    dA = 8 pi/15 T and int sym(n grad_s Y) dA = 8 pi/5 T (eta = 1; numbers,
    or sympy expressions with pi = sympy.pi)."""
    return (-(8 * pi / 15) * fr - (8 * pi / 5) * ft
            + 2 * (lam - 1) * ((8 * pi / 15) * ur + (8 * pi / 5) * ut))


def area_modulus(law, C=0.0):
    """The linearised area-dilatation modulus K/G of a law."""
    if law == "neoHookean":
        return 3.0
    if law == "Skalak":
        return 1.0 + 2.0 * C
    raise ValueError("no small-deformation theory for law %r" % law)


def deformation_slope(K):
    """k in D = k Ca + O(Ca^3), K the area modulus in units of G."""
    return 5.0 * (3.0 * K + 1.0) / (8.0 * K)


def inclination_slope(lam, K):
    """c in theta = pi/4 - c Ca + O(Ca^2) (radians), K in units of G."""
    return ((69 * K**2 * lam + 96 * K**2 + 63 * K * lam + 72 * K + 26 * lam + 24)
            / (32.0 * K * (3 * K + 1)))


def mode_matrices(lam, K):
    """(Q, cE) of the l = 2 modes (A, B) in units eta = a = G = 1:
    dX/dt = cE e - Q X in the frame turning with the vorticity, e the
    amplitude of E (closed forms of derive()'s Q and cE)."""
    import numpy as np
    d = (2 * lam + 3) * (19 * lam + 16)
    Q = np.array([[4 * K * (lam + 4), -12 * (K * lam + 4 * K - 6 * lam - 4)],
                  [-2 * K * (7 * lam + 8), 2 * (21 * K * lam + 24 * K + 26 * lam + 24)]]) / d
    cE = np.array([5.0 / (2 * lam + 3), 5.0 / (2 * (2 * lam + 3))])
    return Q, cE


def linear_response(tStar, Ca, lam, K):
    """D and the inclination theta (radians) against t* = gammaDot t of a
    capsule started spherical in shear, linear in the deformation but with
    the vorticity's rotation of the modes kept whole: on the basis
    T1 = xy + yx, T2 = xx - yy the complex amplitudes Z = X_T1 + i X_T2 obey
    dZ/dt = cE Ca/2 - (Q - i Ca) Z (time in eta a/G, gammaDot = Ca), so
    Z(t) = (Q - i Ca)^-1 (I - exp(-(Q - i Ca) t)) cE Ca/2, D = |Z_A| and
    theta = arg(Z_A)/2 measured from the gradient (pi/4 for Z_A real).
    Its steady D and theta agree with k and c to first order in Ca and keep
    the rotation's higher orders in lam Ca, which grow with lam."""
    import numpy as np
    Q, cE = mode_matrices(lam, K)
    M = Q - 1j * Ca * np.eye(2)
    w, V = np.linalg.eig(M)
    Vi = np.linalg.inv(V)
    b = cE * Ca / 2
    t = np.asarray(tStar, dtype=float) / Ca
    Z = np.array([(V @ np.diag((1 - np.exp(-w * tt)) / w) @ Vi @ b)[0] for tt in t])
    return np.abs(Z), 0.5 * np.arctan2(Z.real, Z.imag)


def membrane_load(K):
    """The linearised membrane's force on the fluid, f = f_r Y n + f_t grad_s Y,
    per mode amplitude: rows (f_r, f_t), columns (A, B), G = 1 (closed forms
    of derive()'s fr, ft)."""
    import numpy as np
    return np.array([[-4.0 * K, 12.0 * K], [2.0 * K, -2.0 * (3 * K + 2)]])


def linear_stresslet(Ca, lam, K):
    """(S_xy/(pi eta a^3 gammaDot), N1/(phi eta gammaDot Ca)) of the steady
    linear response (linear_response's end): the stresslet of its modes,
    S = -int x f dA + (lam - 1) eta int (u n + n u) dA with the mode velocity
    u - W.x = -i Ca Z in the lab frame, whose real part lies along T1 and
    imaginary part along T2 (N1 = phi 2 Im S/(4 pi/3))."""
    import numpy as np
    Q, cE = mode_matrices(lam, K)
    Z = np.linalg.solve(Q - 1j * Ca * np.eye(2), cE * Ca / 2)
    f = membrane_load(K) @ Z
    V = -1j * Ca * Z
    S = mode_stresslet(f[0], f[1], V[0], V[1], lam)
    return float(S.real / (np.pi * Ca)), float(2 * S.imag / (4 * np.pi / 3) / Ca**2)


# The two strain tensors of the shear plane on which the modes and loads
# are written: T1 along the strain of u_x = gammaDot y (E = T1/2), T2 along
# the lag of the steady shape
T1 = ((0.0, 1.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 0.0))
T2 = ((1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, 0.0))


def linear_load(Ca, lam, K):
    """The steady linear response's membrane load on the fluid (linear_stresslet's
    modes), f = sum_k [a_k Y_k n + b_k grad_s Y_k] with Y_k = n.T_k.n on
    T1 = xy + yx, T2 = xx - yy, in units of eta gammaDot (a = 1): the
    coefficients (a_T1, b_T1, a_T2, b_T2).  As Ca -> 0 it is minus the
    traction of a freely rotating rigid sphere, 5 eta E.n: (-5/2, -5/4, 0, 0)
    (E = T1/2; rigid_sphere_traction)."""
    import numpy as np
    Q, cE = mode_matrices(lam, K)
    Z = np.linalg.solve(Q - 1j * Ca * np.eye(2), cE * Ca / 2)
    f = membrane_load(K) @ Z / Ca
    return np.array([f[0].real, f[1].real, f[0].imag, f[1].imag])


def rigid_sphere_traction(point):
    """The traction sigma.n on a rigid sphere (a = eta = 1) held in the pure
    strain u = E.x, E = T1/2, at a point of its surface, from the exact Stokes
    solution of the disturbance (sympy): what the load coefficients of
    linear_load tend to as Ca -> 0 (it equals 5 E.n).  Also the solution's
    momentum residual and velocity there, which a test checks are zero."""
    import sympy as sp
    x, y, z = sp.symbols("x y z", real=True)
    X = sp.Matrix([x, y, z])
    r = sp.sqrt(x**2 + y**2 + z**2)
    E = sp.Matrix([[0, sp.Rational(1, 2), 0], [sp.Rational(1, 2), 0, 0], [0, 0, 0]])
    xEx = (X.T * E * X)[0]
    u = E * X - E * X / r**5 - sp.Rational(5, 2) * (1 / r**5 - 1 / r**7) * xEx * X
    p = -5 * xEx / r**5
    G = sp.Matrix(3, 3, lambda i, j: sp.diff(u[i], X[j]))
    sigma = -p * sp.eye(3) + G + G.T
    at = dict(zip((x, y, z), [sp.nsimplify(c) for c in point]))
    residual = [sp.simplify((sum(sp.diff(u[i], v, 2) for v in X) - sp.diff(p, X[i])).subs(at))
                for i in range(3)]
    return ([float((sigma * X / r)[i].subs(at)) for i in range(3)],
            [float(c) for c in residual], [float(c.subs(at)) for c in u])


def rigid_sphere_tension(n):
    """The membrane tension (a = eta = gammaDot = 1) that carries the load
    -5 E.n of rigid_sphere_traction, E = T1/2, at unit normals n (k, 3):
    tau = 5 [P.E.P + (n.E.n) P], P = I - n n, arrays (k, 3, 3).  A sphere's
    membrane is statically determinate (the trace from the normal balance,
    the rest from the tangential one: no traceless divergence-free tangent
    tensor lives on a sphere), so this is the Ca -> 0 tension of every law;
    its principal values reach +5/2 and -5/2 (a compression)."""
    import numpy as np
    n = np.asarray(n, dtype=float)
    E = 0.5 * np.array(T1)
    P = np.eye(3)[None] - n[:, :, None] * n[:, None, :]
    Y = np.einsum("pi,ij,pj->p", n, E, n)
    return 5 * (P @ E @ P + Y[:, None, None] * P)


def fit_load_modes(points, triangles, force, normals=None):
    """Least-squares fit of a membrane's load onto the modes of linear_load,
    with an isotropic part c n: (a_T1, b_T1, a_T2, b_T2, c) and the rms
    remainder over the surface relative to the rigid sphere's rms 5 |E.n|
    (the part beyond these l = 2 modes).  points (n, 3), triangles (m, 3)
    outward, force (n, 3); the area weights are the triangulation's (each
    point a third of its triangles) and so are the normals unless given (the
    VTK's 'normal': the triangles' are second order in the spacing, 0.1% of
    the tangential part at a 32 x 64 grid); the shape may be the deformed
    one; grad_s Y = 2 (I - n n).T.n."""
    import numpy as np
    X = np.asarray(points, dtype=float)
    F = np.asarray(force, dtype=float)
    tri = np.asarray(triangles, dtype=int)
    cross = np.cross(X[tri[:, 1]] - X[tri[:, 0]], X[tri[:, 2]] - X[tri[:, 0]])
    w = np.zeros(len(X))
    n = np.zeros_like(X)
    for k in range(3):
        np.add.at(w, tri[:, k], 0.5 * np.linalg.norm(cross, axis=1) / 3)
        np.add.at(n, tri[:, k], cross)
    if normals is not None:
        n = np.array(normals, dtype=float)
    n /= np.linalg.norm(n, axis=1)[:, None]
    cols = []
    for T in (np.array(T1), np.array(T2)):
        Tn = n @ T
        Y = np.sum(Tn * n, axis=1)[:, None]
        cols += [Y * n, 2 * (Tn - Y * n)]
    cols.append(n)
    A = np.stack(cols, axis=-1)
    s = np.sqrt(w)[:, None]
    coef = np.linalg.lstsq((A * s[:, :, None]).reshape(-1, A.shape[-1]),
                           (F * s).reshape(-1), rcond=None)[0]
    rest = F - A @ coef
    rigid = 2.5 * n @ np.array(T1)      # 5 E.n
    return coef, float(np.sqrt(np.sum(w * np.sum(rest**2, axis=1))
                                / np.sum(w * np.sum(rigid**2, axis=1))))


def normal_stress_slope(K):
    """n1 in N1/(phi eta gammaDot) = n1 Ca + O(Ca^3), K the area modulus in
    units of G (any viscosity ratio)."""
    return 5.0 * (6.0 * K + 1.0) / (2.0 * K)


def derive():
    """The theory from Lamb's solution (sympy, about a minute).

    Returns a dict of sympy expressions in lam (viscosity ratio) and K
    (area modulus / G): 'k' (D/Ca), 'c' (the inclination's slope), and the
    known limits it is checked against: 'dropRelaxationTime' (eta a /
    sigma units) next to 'chaffeyBrenner'; 'n1' (N1/(phi eta gammaDot Ca))
    and 'rigidStresslet' (the capsule's S_xy/(pi eta a^3 gammaDot) at
    leading order), with the drop's 'dropStresslet' next to 'taylor' and
    'dropN1' next to 'schowalter'.
    """
    import sympy as sp

    x, y, z = sp.symbols("x y z", real=True)
    lam, K = sp.symbols("lam K", positive=True)
    coords = (x, y, z)
    X = sp.Matrix(coords)
    r = sp.sqrt(x**2 + y**2 + z**2)
    T = sp.Matrix([[0, 1, 0], [1, 0, 0], [0, 0, 0]])   # E = T: traceless, symmetric
    p2 = (X.T * T * X)[0]                              # solid harmonic r^2 Y

    def grad(f):
        return sp.Matrix([sp.diff(f, v) for v in coords])

    def jac(u):
        return sp.Matrix(3, 3, lambda i, j: sp.diff(u[i], coords[j]))

    def lap(u):
        return sp.Matrix([sum(sp.diff(ui, v, 2) for v in coords) for ui in u])

    # Lamb's l = 2 solutions at unit viscosity (velocity, pressure): regular
    # inside, decaying outside; each is checked to be a Stokes flow
    inner = [(grad(p2), 0), ((10 * r**2 * T * X - 4 * p2 * X) / 42, p2)]
    pm3 = p2 / r**5
    outer = [(grad(pm3), 0), (X * pm3 / 2, pm3)]
    for u, p in inner + outer:
        assert sp.simplify(lap(u) - grad(p)) == sp.zeros(3, 1)
        assert sp.simplify(sum(sp.diff(u[i], coords[i]) for i in range(3))) == 0

    # Projection on Y n and grad_s Y at a generic point of the unit sphere
    pt = {x: sp.Rational(2, 7), y: sp.Rational(3, 7), z: sp.Rational(6, 7)}
    n = sp.Matrix([pt[x], pt[y], pt[z]])
    Y = (n.T * T * n)[0]
    gY = 2 * (T * n - Y * n)

    def modes(v):
        v = sp.Matrix([sp.simplify(c.subs(pt)) for c in v])
        a = (v.T * n)[0] / Y
        t = v - (v.T * n)[0] * n
        b = (t.T * gY)[0] / (gY.T * gY)[0]
        assert sp.simplify(t - b * gY) == sp.zeros(3, 1), "not an l = 2 spheroidal field"
        return sp.simplify(a), sp.simplify(b)

    def traction(u, p, mu):
        # viscosity mu: the pressure of the unit-viscosity solution scales too
        return mu * (-p * sp.eye(3) + jac(u) + jac(u).T) * X / r

    c1, c2, d1, d2, Fr, Ft = sp.symbols("c1 c2 d1 d2 Fr Ft")
    ext = [(T * X, 0)] + outer          # far field E.x and the disturbance
    eModes = [(modes(u), modes(traction(u, p, 1))) for u, p in ext]
    iModes = [(modes(u), modes(traction(u, p, lam))) for u, p in inner]

    def combine(amps, data, which, k):
        return sum(a * d[which][k] for a, d in zip(amps, data))
    uo = [combine([1, c1, c2], eModes, 0, k) for k in range(2)]
    ui = [combine([d1, d2], iModes, 0, k) for k in range(2)]
    to = [combine([1, c1, c2], eModes, 1, k) for k in range(2)]
    ti = [combine([d1, d2], iModes, 1, k) for k in range(2)]
    # Continuous velocity; traction jump (sigma_o - sigma_i).n = -f, f the
    # interface's force on the fluid, f = Fr Y n + Ft grad_s Y
    sol = sp.solve([uo[0] - ui[0], uo[1] - ui[1], to[0] - ti[0] + Fr, to[1] - ti[1] + Ft],
                   [c1, c2, d1, d2], dict=True)[0]
    Vr = sp.simplify(uo[0].subs(sol))
    Vt = sp.simplify(uo[1].subs(sol))

    A, B = sp.symbols("A B")
    # The drop: surface tension 1, f = -4 A Y n (mean curvature of r = 1 + A Y)
    dropTime = sp.factor(1 / (-sp.diff(Vr.subs({Fr: -4 * A, Ft: 0}), A)))

    # The membrane (G = 1): linear tension of the displacement, f = div_s tau
    nn = X / r
    Yf = (nn.T * T * nn)[0]
    P = sp.eye(3) - nn * nn.T
    xi = A * Yf * nn + B * (P * grad(Yf) * r)
    gs = P * jac(xi).T
    eps = (P * gs * P + (P * gs * P).T) / 2
    tau = 2 * eps + (K - 1) * eps.trace() * P
    f = sp.Matrix([sum(P[i, k] * sp.diff(tau[i, j], coords[k])
                       for i in range(3) for k in range(3)) for j in range(3)])
    fr, ft = modes(f)

    V = sp.Matrix([Vr.subs({Fr: fr, Ft: ft}), Vt.subs({Fr: fr, Ft: ft})])
    Q = -V.jacobian([A, B])
    cE = V.subs({A: 0, B: 0})
    Qi = Q.inv()
    first = sp.simplify(Qi * cE)
    second = sp.simplify(Qi * Qi * cE)
    # The stresslet of the steady shape in shear u = gammaDot y (G = eta =
    # a = 1, Ca = g): on the basis T1 = xy + yx (E = g T1/2) and T2 = xx - yy,
    # the vorticity turns T1 into T2 at the rate g (the Jaumann rate).  The
    # amplitudes (A, B) are first = Q^-1 cE per unit E on T1, g Q^-1 of that
    # on T2; the mode velocity u - W.x is -Q X on T2 (mode_stresslet)
    g = sp.Symbol("g", positive=True)
    pi = sp.pi

    def stresslet(fa, fb, ua, ub):
        return mode_stresslet(fa, fb, ua, ub, lam, pi)

    def membraneLoad(X):
        s = {A: X[0], B: X[1]}
        return fr.subs(s), ft.subs(s)
    X1 = g / 2 * first
    X2 = g**2 / 2 * second
    U2 = -Q * X2
    S1 = stresslet(*(membraneLoad(X1) + (0, 0)))
    S2 = stresslet(*(membraneLoad(X2) + (U2[0], U2[1])))

    # The drop: shape A only, its surface velocity from the same modes
    VrA = Vr.subs({Fr: -4 * A, Ft: 0})
    VtA = Vt.subs({Fr: -4 * A, Ft: 0})
    Qd = -sp.diff(VrA, A)
    dVt = sp.diff(VtA, A)
    A1 = g / 2 * VrA.subs(A, 0) / Qd
    A2 = g * A1 / Qd
    dropS1 = stresslet(-4 * A1, 0, 0, VtA.subs(A, 0) * g / 2 + dVt * A1)
    dropS2 = stresslet(-4 * A2, 0, -Qd * A2, dVt * A2)
    # N1 = phi (S_xx - S_yy)/(4 pi/3) = phi 2 S2/(4 pi/3), over g Ca = g^2
    normal = 2 / (4 * pi / 3) / g**2

    # Z = (Q + i gammaDot)^-1 cE (i gammaDot/2): D = |Z_A|, theta = arg(Z_A)/2
    return {
        "fr": sp.expand(fr),
        "ft": sp.expand(ft),
        "Q": Q.applyfunc(lambda q: sp.factor(sp.simplify(q))),
        "cE": cE.applyfunc(lambda q: sp.factor(sp.simplify(q))),
        "n1": sp.factor(sp.simplify(S2 * normal)),
        "rigidStresslet": sp.simplify(S1 / g / pi),
        "dropStresslet": sp.factor(sp.simplify(dropS1 / g / pi)),
        "taylor": sp.factor(sp.Rational(10, 3) * (5 * lam + 2) / (5 * (lam + 1))),
        "dropN1": sp.factor(sp.simplify(dropS2 * normal)),
        "schowalter": sp.factor((19 * lam + 16)**2 / (40 * (lam + 1)**2)),
        "k": sp.factor(first[0] / 2),
        "c": sp.factor(second[0] / first[0] / 2),
        "dropRelaxationTime": dropTime,
        "chaffeyBrenner": sp.factor((19 * lam + 16) * (2 * lam + 3) / (40 * (lam + 1))),
        "symbols": (lam, K),
    }


if __name__ == "__main__":
    d = derive()
    for key in ("k", "c", "dropRelaxationTime", "chaffeyBrenner", "n1", "rigidStresslet",
                "dropStresslet", "taylor", "dropN1", "schowalter"):
        print(key, "=", d[key])
