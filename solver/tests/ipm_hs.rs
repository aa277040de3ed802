//! Hock–Schittkowski problems (the visible set of `hs-visible.md`), written with the
//! AD block helper and solved from the standard start point with default settings.
//! Each is graded as in hs-visible.md: status solved (or acceptable),
//! |f − f*| ≤ 1e-6·max(1, |f*|) and max violation ≤ 1e-6. `iteration_parity`
//! prints our iteration counts next to Ipopt 3.14's and checks the 80 % target.

use polyfly_solver::ad::Scalar;
use polyfly_solver::block::{BlockNlp, BlockNlpBuilder, ConstraintBlock, ObjectiveBlock};
use polyfly_solver::{Settings, SolveResult, Solver};

const I: f64 = f64::INFINITY;

/// A constant of any scalar type (for constants on the left of an operator).
fn k<S: Scalar>(v: f64) -> S {
    S::cst(v)
}

/// One test problem.
struct Case {
    name: &'static str,
    nlp: BlockNlp,
    f_star: f64,
    ipopt_iterations: usize,
}

macro_rules! hs {
    ($name:ident, n = $n:literal, m = $m:literal,
     f = |$x:ident| $f:expr,
     g = |$gx:ident, $g:ident| $gbody:block,
     xl = $xl:expr, xu = $xu:expr, gl = $gl:expr, gu = $gu:expr, x0 = $x0:expr,
     fstar = $fs:expr, ipopt = $ip:expr) => {
        #[allow(non_snake_case, unused_variables, clippy::all)]
        mod $name {
            use super::*;
            pub struct Obj;
            impl ObjectiveBlock<$n> for Obj {
                fn eval<S: Scalar>(&self, $x: &[S; $n]) -> S {
                    $f
                }
            }
            pub struct Con;
            impl ConstraintBlock<$n, $m> for Con {
                fn eval<S: Scalar>(&self, $gx: &[S; $n], $g: &mut [S; $m]) {
                    $gbody
                }
            }
            pub fn case() -> Case {
                let xl: [f64; $n] = $xl;
                let xu: [f64; $n] = $xu;
                let gl: [f64; $m] = $gl;
                let gu: [f64; $m] = $gu;
                let x0: [f64; $n] = $x0;
                let mut b = BlockNlpBuilder::new($n);
                for i in 0..$n {
                    b.set_variable_bounds(i, xl[i], xu[i]).unwrap();
                }
                b.set_initial_point(&x0).unwrap();
                let vars: [usize; $n] = std::array::from_fn(|i| i);
                b.add_objective_block(vars, Obj).unwrap();
                if $m > 0 {
                    let rows = b.add_rows(&gl, &gu).unwrap();
                    let rs: [usize; $m] = std::array::from_fn(|j| rows.start + j);
                    b.add_constraint_block(vars, rs, Con).unwrap();
                }
                Case {
                    name: stringify!($name),
                    nlp: b.build().unwrap(),
                    f_star: $fs,
                    ipopt_iterations: $ip,
                }
            }
        }
    };
}

hs!(
    hs001,
    n = 2,
    m = 0,
    f = |x| (x[1] - x[0] * x[0]).sq() * 100.0 + (x[0] - 1.0).sq(),
    g = |x, g| {},
    xl = [-I, -1.5],
    xu = [I, I],
    gl = [],
    gu = [],
    x0 = [-2.0, 1.0],
    fstar = 0.0,
    ipopt = 25
);
hs!(
    hs003,
    n = 2,
    m = 0,
    f = |x| x[1] + (x[1] - x[0]).sq() * 1e-5,
    g = |x, g| {},
    xl = [-I, 0.0],
    xu = [I, I],
    gl = [],
    gu = [],
    x0 = [10.0, 1.0],
    fstar = 0.0,
    ipopt = 4
);
hs!(
    hs004,
    n = 2,
    m = 0,
    f = |x| (x[0] + 1.0).powi(3) / 3.0 + x[1],
    g = |x, g| {},
    xl = [1.0, 0.0],
    xu = [I, I],
    gl = [],
    gu = [],
    x0 = [1.125, 0.125],
    fstar = 8.0 / 3.0,
    ipopt = 5
);
hs!(
    hs006,
    n = 2,
    m = 1,
    f = |x| (k::<S>(1.0) - x[0]).sq(),
    g = |x, g| {
        g[0] = (x[1] - x[0] * x[0]) * 10.0;
    },
    xl = [-I; 2],
    xu = [I; 2],
    gl = [0.0],
    gu = [0.0],
    x0 = [-1.2, 1.0],
    fstar = 0.0,
    ipopt = 5
);
hs!(
    hs007,
    n = 2,
    m = 1,
    f = |x| (x[0] * x[0] + 1.0).ln() - x[1],
    g = |x, g| {
        g[0] = (x[0] * x[0] + 1.0).sq() + x[1] * x[1];
    },
    xl = [-I; 2],
    xu = [I; 2],
    gl = [4.0],
    gu = [4.0],
    x0 = [2.0, 2.0],
    fstar = -1.7320508075688772,
    ipopt = 27
);
hs!(
    hs009,
    n = 2,
    m = 1,
    f = |x| (x[0] * (std::f64::consts::PI / 12.0)).sin()
        * (x[1] * (std::f64::consts::PI / 16.0)).cos(),
    g = |x, g| {
        g[0] = x[0] * 4.0 - x[1] * 3.0;
    },
    xl = [-I; 2],
    xu = [I; 2],
    gl = [0.0],
    gu = [0.0],
    x0 = [0.0, 0.0],
    fstar = -0.5,
    ipopt = 3
);
hs!(
    hs010,
    n = 2,
    m = 1,
    f = |x| x[0] - x[1],
    g = |x, g| {
        g[0] = x[0] * x[0] * (-3.0) + x[0] * x[1] * 2.0 - x[1] * x[1] + 1.0;
    },
    xl = [-I; 2],
    xu = [I; 2],
    gl = [0.0],
    gu = [I],
    x0 = [-10.0, 10.0],
    fstar = -1.0,
    ipopt = 12
);
hs!(
    hs011,
    n = 2,
    m = 1,
    f = |x| (x[0] - 5.0).sq() + x[1] * x[1] - 25.0,
    g = |x, g| {
        g[0] = x[1] - x[0] * x[0];
    },
    xl = [-I; 2],
    xu = [I; 2],
    gl = [0.0],
    gu = [I],
    x0 = [4.9, 0.1],
    fstar = -8.498464223,
    ipopt = 8
);
hs!(
    hs012,
    n = 2,
    m = 1,
    f = |x| x[0] * x[0] * 0.5 + x[1] * x[1] - x[0] * x[1] - x[0] * 7.0 - x[1] * 7.0,
    g = |x, g| {
        g[0] = k::<S>(25.0) - x[0] * x[0] * 4.0 - x[1] * x[1];
    },
    xl = [-I; 2],
    xu = [I; 2],
    gl = [0.0],
    gu = [I],
    x0 = [0.0, 0.0],
    fstar = -30.0,
    ipopt = 8
);
hs!(
    hs014,
    n = 2,
    m = 2,
    f = |x| (x[0] - 2.0).sq() + (x[1] - 1.0).sq(),
    g = |x, g| {
        g[0] = x[0] * x[0] * (-0.25) - x[1] * x[1] + 1.0;
        g[1] = x[0] - x[1] * 2.0 + 1.0;
    },
    xl = [-I; 2],
    xu = [I; 2],
    gl = [0.0, 0.0],
    gu = [I, 0.0],
    x0 = [2.0, 2.0],
    fstar = 1.393464980689302,
    ipopt = 7
);
hs!(
    hs015,
    n = 2,
    m = 2,
    f = |x| (x[1] - x[0] * x[0]).sq() * 100.0 + (x[0] - 1.0).sq(),
    g = |x, g| {
        g[0] = x[0] * x[1] - 1.0;
        g[1] = x[0] + x[1] * x[1];
    },
    xl = [-I, -I],
    xu = [0.5, I],
    gl = [0.0, 0.0],
    gu = [I, I],
    x0 = [-2.0, 1.0],
    fstar = 306.5,
    ipopt = 16
);
hs!(
    hs018,
    n = 2,
    m = 2,
    f = |x| x[0] * x[0] * 0.01 + x[1] * x[1],
    g = |x, g| {
        g[0] = x[0] * x[1] - 25.0;
        g[1] = x[0] * x[0] + x[1] * x[1] - 25.0;
    },
    xl = [2.0, 0.0],
    xu = [50.0, 50.0],
    gl = [0.0, 0.0],
    gu = [I, I],
    x0 = [2.0, 2.0],
    fstar = 5.0,
    ipopt = 15
);
hs!(
    hs021,
    n = 2,
    m = 1,
    f = |x| x[0] * x[0] * 0.01 + x[1] * x[1] - 100.0,
    g = |x, g| {
        g[0] = x[0] * 10.0 - x[1] - 10.0;
    },
    xl = [2.0, -50.0],
    xu = [50.0, 50.0],
    gl = [0.0],
    gu = [I],
    x0 = [-1.0, -1.0],
    fstar = -99.96,
    ipopt = 8
);
hs!(
    hs024,
    n = 2,
    m = 3,
    f = |x| ((x[0] - 3.0).sq() - 9.0) * x[1].powi(3) / (27.0 * 3f64.sqrt()),
    g = |x, g| {
        let r3 = 3f64.sqrt();
        g[0] = x[0] / r3 - x[1];
        g[1] = x[0] + x[1] * r3;
        g[2] = k::<S>(6.0) - x[0] - x[1] * r3;
    },
    xl = [0.0, 0.0],
    xu = [I, I],
    gl = [0.0; 3],
    gu = [I; 3],
    x0 = [1.0, 0.5],
    fstar = -1.0,
    ipopt = 12
);
hs!(
    hs026,
    n = 3,
    m = 1,
    f = |x| (x[0] - x[1]).sq() + (x[1] - x[2]).powi(4),
    g = |x, g| {
        g[0] = (x[1] * x[1] + 1.0) * x[0] + x[2].powi(4) - 3.0;
    },
    xl = [-I; 3],
    xu = [I; 3],
    gl = [0.0],
    gu = [0.0],
    x0 = [-2.6, 2.0, 2.0],
    fstar = 0.0,
    ipopt = 25
);
hs!(
    hs028,
    n = 3,
    m = 1,
    f = |x| (x[0] + x[1]).sq() + (x[1] + x[2]).sq(),
    g = |x, g| {
        g[0] = x[0] + x[1] * 2.0 + x[2] * 3.0;
    },
    xl = [-I; 3],
    xu = [I; 3],
    gl = [1.0],
    gu = [1.0],
    x0 = [-4.0, 1.0, 1.0],
    fstar = 0.0,
    ipopt = 1
);
hs!(
    hs029,
    n = 3,
    m = 1,
    f = |x| -(x[0] * x[1] * x[2]),
    g = |x, g| {
        g[0] = k::<S>(48.0) - x[0] * x[0] - x[1] * x[1] * 2.0 - x[2] * x[2] * 4.0;
    },
    xl = [-I; 3],
    xu = [I; 3],
    gl = [0.0],
    gu = [I],
    x0 = [1.0; 3],
    fstar = -22.627416997969522,
    ipopt = 8
);
hs!(
    hs031,
    n = 3,
    m = 1,
    f = |x| x[0] * x[0] * 9.0 + x[1] * x[1] + x[2] * x[2] * 9.0,
    g = |x, g| {
        g[0] = x[0] * x[1] - 1.0;
    },
    xl = [-10.0, 1.0, -10.0],
    xu = [10.0, 10.0, 1.0],
    gl = [0.0],
    gu = [I],
    x0 = [1.0; 3],
    fstar = 6.0,
    ipopt = 7
);
hs!(
    hs034,
    n = 3,
    m = 2,
    f = |x| -x[0],
    g = |x, g| {
        g[0] = x[1] - x[0].exp();
        g[1] = x[2] - x[1].exp();
    },
    xl = [0.0; 3],
    xu = [100.0, 100.0, 10.0],
    gl = [0.0; 2],
    gu = [I; 2],
    x0 = [0.0, 1.05, 2.9],
    fstar = -0.834032445247956,
    ipopt = 9
);
hs!(
    hs035,
    n = 3,
    m = 1,
    f = |x| k::<S>(9.0) - x[0] * 8.0 - x[1] * 6.0 - x[2] * 4.0
        + x[0] * x[0] * 2.0
        + x[1] * x[1] * 2.0
        + x[2] * x[2]
        + x[0] * x[1] * 2.0
        + x[0] * x[2] * 2.0,
    g = |x, g| {
        g[0] = k::<S>(3.0) - x[0] - x[1] - x[2] * 2.0;
    },
    xl = [0.0; 3],
    xu = [I; 3],
    gl = [0.0],
    gu = [I],
    x0 = [0.5; 3],
    fstar = 1.0 / 9.0,
    ipopt = 7
);
hs!(
    hs038,
    n = 4,
    m = 0,
    f = |x| (x[1] - x[0] * x[0]).sq() * 100.0
        + (x[0] - 1.0).sq()
        + (x[3] - x[2] * x[2]).sq() * 90.0
        + (x[2] - 1.0).sq()
        + ((x[1] - 1.0).sq() + (x[3] - 1.0).sq()) * 10.1
        + (x[1] - 1.0) * (x[3] - 1.0) * 19.8,
    g = |x, g| {},
    xl = [-10.0; 4],
    xu = [10.0; 4],
    gl = [],
    gu = [],
    x0 = [-3.0, -1.0, -3.0, -1.0],
    fstar = 0.0,
    ipopt = 40
);
hs!(
    hs039,
    n = 4,
    m = 2,
    f = |x| -x[0],
    g = |x, g| {
        g[0] = x[1] - x[0].powi(3) - x[2] * x[2];
        g[1] = x[0] * x[0] - x[1] - x[3] * x[3];
    },
    xl = [-I; 4],
    xu = [I; 4],
    gl = [0.0; 2],
    gu = [0.0; 2],
    x0 = [2.0; 4],
    fstar = -1.0,
    ipopt = 13
);
hs!(
    hs040,
    n = 4,
    m = 3,
    f = |x| -(x[0] * x[1] * x[2] * x[3]),
    g = |x, g| {
        g[0] = x[0].powi(3) + x[1] * x[1] - 1.0;
        g[1] = x[0] * x[0] * x[3] - x[2];
        g[2] = x[3] * x[3] - x[1];
    },
    xl = [-I; 4],
    xu = [I; 4],
    gl = [0.0; 3],
    gu = [0.0; 3],
    x0 = [0.8; 4],
    fstar = -0.25,
    ipopt = 3
);
hs!(
    hs042,
    n = 4,
    m = 2,
    f = |x| (x[0] - 1.0).sq() + (x[1] - 2.0).sq() + (x[2] - 3.0).sq() + (x[3] - 4.0).sq(),
    g = |x, g| {
        g[0] = x[0] - 2.0;
        g[1] = x[2] * x[2] + x[3] * x[3] - 2.0;
    },
    xl = [-I; 4],
    xu = [I; 4],
    gl = [0.0; 2],
    gu = [0.0; 2],
    x0 = [1.0; 4],
    fstar = 13.857864376269049,
    ipopt = 4
);
hs!(
    hs043,
    n = 4,
    m = 3,
    f = |x| x[0] * x[0] + x[1] * x[1] + x[2] * x[2] * 2.0 + x[3] * x[3]
        - x[0] * 5.0
        - x[1] * 5.0
        - x[2] * 21.0
        + x[3] * 7.0,
    g = |x, g| {
        g[0] = k::<S>(8.0) - x[0] * x[0] - x[1] * x[1] - x[2] * x[2] - x[3] * x[3] - x[0] + x[1]
            - x[2]
            + x[3];
        g[1] = k::<S>(10.0) - x[0] * x[0] - x[1] * x[1] * 2.0 - x[2] * x[2] - x[3] * x[3] * 2.0
            + x[0]
            + x[3];
        g[2] =
            k::<S>(5.0) - x[0] * x[0] * 2.0 - x[1] * x[1] - x[2] * x[2] - x[0] * 2.0 + x[1] + x[3];
    },
    xl = [-I; 4],
    xu = [I; 4],
    gl = [0.0; 3],
    gu = [I; 3],
    x0 = [0.0; 4],
    fstar = -44.0,
    ipopt = 9
);
hs!(
    hs048,
    n = 5,
    m = 2,
    f = |x| (x[0] - 1.0).sq() + (x[1] - x[2]).sq() + (x[3] - x[4]).sq(),
    g = |x, g| {
        g[0] = x[0] + x[1] + x[2] + x[3] + x[4] - 5.0;
        g[1] = x[2] - (x[3] + x[4]) * 2.0 + 3.0;
    },
    xl = [-I; 5],
    xu = [I; 5],
    gl = [0.0; 2],
    gu = [0.0; 2],
    x0 = [3.0, 5.0, -3.0, 2.0, -2.0],
    fstar = 0.0,
    ipopt = 1
);
hs!(
    hs051,
    n = 5,
    m = 3,
    f = |x| (x[0] - x[1]).sq() + (x[1] + x[2] - 2.0).sq() + (x[3] - 1.0).sq() + (x[4] - 1.0).sq(),
    g = |x, g| {
        g[0] = x[0] + x[1] * 3.0 - 4.0;
        g[1] = x[2] + x[3] - x[4] * 2.0;
        g[2] = x[1] - x[4];
    },
    xl = [-I; 5],
    xu = [I; 5],
    gl = [0.0; 3],
    gu = [0.0; 3],
    x0 = [2.5, 0.5, 2.0, -1.0, 0.5],
    fstar = 0.0,
    ipopt = 1
);
hs!(
    hs056,
    n = 7,
    m = 4,
    f = |x| -(x[0] * x[1] * x[2]),
    g = |x, g| {
        g[0] = x[0] - x[3].sin().sq() * 4.2;
        g[1] = x[1] - x[4].sin().sq() * 4.2;
        g[2] = x[2] - x[5].sin().sq() * 4.2;
        g[3] = x[0] + x[1] * 2.0 + x[2] * 2.0 - x[6].sin().sq() * 7.2;
    },
    xl = [-I; 7],
    xu = [I; 7],
    gl = [0.0; 4],
    gu = [0.0; 4],
    x0 = [
        1.0,
        1.0,
        1.0,
        0.509739678831507,
        0.509739678831507,
        0.509739678831507,
        0.9851107833377457
    ],
    fstar = -3.456,
    ipopt = 10
);
hs!(
    hs060,
    n = 3,
    m = 1,
    f = |x| (x[0] - 1.0).sq() + (x[0] - x[1]).sq() + (x[1] - x[2]).powi(4),
    g = |x, g| {
        g[0] = x[0] * (x[1] * x[1] + 1.0) + x[2].powi(4) - (4.0 + 3.0 * 2f64.sqrt());
    },
    xl = [-10.0; 3],
    xu = [10.0; 3],
    gl = [0.0],
    gu = [0.0],
    x0 = [2.0; 3],
    fstar = 0.03256820025,
    ipopt = 7
);
hs!(
    hs063,
    n = 3,
    m = 2,
    f = |x| k::<S>(1000.0)
        - x[0] * x[0]
        - x[1] * x[1] * 2.0
        - x[2] * x[2]
        - x[0] * x[1]
        - x[0] * x[2],
    g = |x, g| {
        g[0] = x[0] * 8.0 + x[1] * 14.0 + x[2] * 7.0 - 56.0;
        g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 25.0;
    },
    xl = [0.0; 3],
    xu = [I; 3],
    gl = [0.0; 2],
    gu = [0.0; 2],
    x0 = [2.0; 3],
    fstar = 961.7151721,
    ipopt = 7
);
hs!(
    hs065,
    n = 3,
    m = 1,
    f = |x| (x[0] - x[1]).sq() + (x[0] + x[1] - 10.0).sq() / 9.0 + (x[2] - 5.0).sq(),
    g = |x, g| {
        g[0] = k::<S>(48.0) - x[0] * x[0] - x[1] * x[1] - x[2] * x[2];
    },
    xl = [-4.5, -4.5, -5.0],
    xu = [4.5, 4.5, 5.0],
    gl = [0.0],
    gu = [I],
    x0 = [-5.0, 5.0, 0.0],
    fstar = 0.9535288567,
    ipopt = 28
);
hs!(
    hs071,
    n = 4,
    m = 2,
    f = |x| x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2],
    g = |x, g| {
        g[0] = x[0] * x[1] * x[2] * x[3];
        g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    },
    xl = [1.0; 4],
    xu = [5.0; 4],
    gl = [25.0, 40.0],
    gu = [I, 40.0],
    x0 = [1.0, 5.0, 5.0, 1.0],
    fstar = 17.0140173,
    ipopt = 8
);
hs!(
    hs074,
    n = 4,
    m = 4,
    f = |x| x[0] * 3.0 + x[0].powi(3) * 1e-6 + x[1] * 2.0 + x[1].powi(3) * (2e-6 / 3.0),
    g = |x, g| {
        g[0] = x[3] - x[2];
        g[1] = (-x[2] - 0.25).sin() * 1000.0 + (-x[3] - 0.25).sin() * 1000.0 + 894.8 - x[0];
        g[2] = (x[2] - 0.25).sin() * 1000.0 + (x[2] - x[3] - 0.25).sin() * 1000.0 + 894.8 - x[1];
        g[3] = (x[3] - 0.25).sin() * 1000.0 + (x[3] - x[2] - 0.25).sin() * 1000.0 + 1294.8;
    },
    xl = [0.0, 0.0, -0.55, -0.55],
    xu = [1200.0, 1200.0, 0.55, 0.55],
    gl = [-0.55, 0.0, 0.0, 0.0],
    gu = [0.55, 0.0, 0.0, 0.0],
    x0 = [0.0; 4],
    fstar = 5126.4981,
    ipopt = 9
);
hs!(
    hs076,
    n = 4,
    m = 3,
    f = |x| x[0] * x[0] + x[1] * x[1] * 0.5 + x[2] * x[2] + x[3] * x[3] * 0.5 - x[0] * x[2]
        + x[2] * x[3]
        - x[0]
        - x[1] * 3.0
        + x[2]
        - x[3],
    g = |x, g| {
        g[0] = k::<S>(5.0) - x[0] - x[1] * 2.0 - x[2] - x[3];
        g[1] = k::<S>(4.0) - x[0] * 3.0 - x[1] - x[2] * 2.0 + x[3];
        g[2] = x[1] + x[2] * 4.0 - 1.5;
    },
    xl = [0.0; 4],
    xu = [I; 4],
    gl = [0.0; 3],
    gu = [I; 3],
    x0 = [0.5; 4],
    fstar = -4.681818181,
    ipopt = 7
);
hs!(
    hs077,
    n = 5,
    m = 2,
    f = |x| (x[0] - 1.0).sq()
        + (x[0] - x[1]).sq()
        + (x[2] - 1.0).sq()
        + (x[3] - 1.0).powi(4)
        + (x[4] - 1.0).powi(6),
    g = |x, g| {
        g[0] = x[0] * x[0] * x[3] + (x[3] - x[4]).sin() - 2.0 * 2f64.sqrt();
        g[1] = x[1] + x[2].powi(4) * x[3] * x[3] - (8.0 + 2f64.sqrt());
    },
    xl = [-I; 5],
    xu = [I; 5],
    gl = [0.0; 2],
    gu = [0.0; 2],
    x0 = [2.0; 5],
    fstar = 0.24150513,
    ipopt = 11
);
hs!(
    hs080,
    n = 5,
    m = 3,
    f = |x| (x[0] * x[1] * x[2] * x[3] * x[4]).exp(),
    g = |x, g| {
        g[0] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3] + x[4] * x[4] - 10.0;
        g[1] = x[1] * x[2] - x[3] * x[4] * 5.0;
        g[2] = x[0].powi(3) + x[1].powi(3) + 1.0;
    },
    xl = [-2.3, -2.3, -3.2, -3.2, -3.2],
    xu = [2.3, 2.3, 3.2, 3.2, 3.2],
    gl = [0.0; 3],
    gu = [0.0; 3],
    x0 = [-2.0, 2.0, 2.0, -1.0, -1.0],
    fstar = 0.0539498478,
    ipopt = 6
);
hs!(
    hs093,
    n = 6,
    m = 2,
    f = |x| x[0] * x[3] * (x[0] + x[1] + x[2]) * 0.0204
        + x[1] * x[2] * (x[0] + x[1] * 1.57 + x[3]) * 0.0187
        + x[0] * x[3] * x[4] * x[4] * (x[0] + x[1] + x[2]) * 0.0607
        + x[1] * x[2] * x[5] * x[5] * (x[0] + x[1] * 1.57 + x[3]) * 0.0437,
    g = |x, g| {
        g[0] = x[0] * x[1] * x[2] * x[3] * x[4] * x[5] * 0.001 - 2.07;
        g[1] = k::<S>(1.0)
            - x[0] * x[3] * x[4] * x[4] * (x[0] + x[1] + x[2]) * 0.00062
            - x[1] * x[2] * x[5] * x[5] * (x[0] + x[1] * 1.57 + x[3]) * 0.00058;
    },
    xl = [0.0; 6],
    xu = [I; 6],
    gl = [0.0; 2],
    gu = [I; 2],
    x0 = [5.54, 4.4, 12.02, 11.82, 0.702, 0.852],
    fstar = 135.075961,
    ipopt = 8
);
hs!(
    hs100,
    n = 7,
    m = 4,
    f = |x| (x[0] - 10.0).sq()
        + (x[1] - 12.0).sq() * 5.0
        + x[2].powi(4)
        + (x[3] - 11.0).sq() * 3.0
        + x[4].powi(6) * 10.0
        + x[5] * x[5] * 7.0
        + x[6].powi(4)
        - x[5] * x[6] * 4.0
        - x[5] * 10.0
        - x[6] * 8.0,
    g = |x, g| {
        g[0] = k::<S>(127.0)
            - x[0] * x[0] * 2.0
            - x[1].powi(4) * 3.0
            - x[2]
            - x[3] * x[3] * 4.0
            - x[4] * 5.0;
        g[1] = k::<S>(282.0) - x[0] * 7.0 - x[1] * 3.0 - x[2] * x[2] * 10.0 - x[3] + x[4];
        g[2] = k::<S>(196.0) - x[0] * 23.0 - x[1] * x[1] - x[5] * x[5] * 6.0 + x[6] * 8.0;
        g[3] =
            x[0] * x[0] * (-4.0) - x[1] * x[1] + x[0] * x[1] * 3.0 - x[2] * x[2] * 2.0 - x[5] * 5.0
                + x[6] * 11.0;
    },
    xl = [-I; 7],
    xu = [I; 7],
    gl = [0.0; 4],
    gu = [I; 4],
    x0 = [1.0, 2.0, 0.0, 4.0, 0.0, 1.0, 1.0],
    fstar = 680.6300573,
    ipopt = 11
);

/// The HS104 objective F, also its fifth constraint.
fn hs104_f<S: Scalar>(x: &[S; 8]) -> S {
    x[0].powf(0.67) * x[6].powf(-0.67) * 0.4 + x[1].powf(0.67) * x[7].powf(-0.67) * 0.4 + 10.0
        - x[0]
        - x[1]
}
hs!(
    hs104,
    n = 8,
    m = 5,
    f = |x| hs104_f(x),
    g = |x, g| {
        g[0] = k::<S>(1.0) - x[4] * x[6] * 0.0588 - x[0] * 0.1;
        g[1] = k::<S>(1.0) - x[5] * x[7] * 0.0588 - x[0] * 0.1 - x[1] * 0.1;
        g[2] = k::<S>(1.0)
            - x[2] * 4.0 / x[4]
            - k::<S>(2.0) / (x[2].powf(0.71) * x[4])
            - x[6] * 0.0588 / x[2].powf(1.3);
        g[3] = k::<S>(1.0)
            - x[3] * 4.0 / x[5]
            - k::<S>(2.0) / (x[3].powf(0.71) * x[5])
            - x[7] * 0.0588 / x[3].powf(1.3);
        g[4] = hs104_f(x);
    },
    xl = [0.1; 8],
    xu = [10.0; 8],
    gl = [0.0, 0.0, 0.0, 0.0, 1.0],
    gu = [I, I, I, I, 4.2],
    x0 = [6.0, 3.0, 0.4, 0.2, 6.0, 6.0, 1.0, 0.5],
    fstar = 3.9511634396,
    ipopt = 8
);
hs!(
    hs113,
    n = 10,
    m = 8,
    f = |x| x[0] * x[0] + x[1] * x[1] + x[0] * x[1] - x[0] * 14.0 - x[1] * 16.0
        + (x[2] - 10.0).sq()
        + (x[3] - 5.0).sq() * 4.0
        + (x[4] - 3.0).sq()
        + (x[5] - 1.0).sq() * 2.0
        + x[6] * x[6] * 5.0
        + (x[7] - 11.0).sq() * 7.0
        + (x[8] - 10.0).sq() * 2.0
        + (x[9] - 7.0).sq()
        + 45.0,
    g = |x, g| {
        g[0] = k::<S>(105.0) - x[0] * 4.0 - x[1] * 5.0 + x[6] * 3.0 - x[7] * 9.0;
        g[1] = x[0] * (-10.0) + x[1] * 8.0 + x[6] * 17.0 - x[7] * 2.0;
        g[2] = x[0] * 8.0 - x[1] * 2.0 - x[8] * 5.0 + x[9] * 2.0 + 12.0;
        g[3] = (x[0] - 2.0).sq() * (-3.0) - (x[1] - 3.0).sq() * 4.0 - x[2] * x[2] * 2.0
            + x[3] * 7.0
            + 120.0;
        g[4] = x[0] * x[0] * (-5.0) - x[1] * 8.0 - (x[2] - 6.0).sq() + x[3] * 2.0 + 40.0;
        g[5] =
            (x[0] - 8.0).sq() * (-0.5) - (x[1] - 4.0).sq() * 2.0 - x[4] * x[4] * 3.0 + x[5] + 30.0;
        g[6] =
            -(x[0] * x[0]) - (x[1] - 2.0).sq() * 2.0 + x[0] * x[1] * 2.0 - x[4] * 14.0 + x[5] * 6.0;
        g[7] = x[0] * 3.0 - x[1] * 6.0 - (x[8] - 8.0).sq() * 12.0 + x[9] * 7.0;
    },
    xl = [-I; 10],
    xu = [I; 10],
    gl = [0.0; 8],
    gu = [I; 8],
    x0 = [2.0, 3.0, 5.0, 5.0, 1.0, 2.0, 7.0, 3.0, 6.0, 10.0],
    fstar = 24.3062091,
    ipopt = 11
);

fn all_cases() -> Vec<Case> {
    vec![
        hs001::case(),
        hs003::case(),
        hs004::case(),
        hs006::case(),
        hs007::case(),
        hs009::case(),
        hs010::case(),
        hs011::case(),
        hs012::case(),
        hs014::case(),
        hs015::case(),
        hs018::case(),
        hs021::case(),
        hs024::case(),
        hs026::case(),
        hs028::case(),
        hs029::case(),
        hs031::case(),
        hs034::case(),
        hs035::case(),
        hs038::case(),
        hs039::case(),
        hs040::case(),
        hs042::case(),
        hs043::case(),
        hs048::case(),
        hs051::case(),
        hs056::case(),
        hs060::case(),
        hs063::case(),
        hs065::case(),
        hs071::case(),
        hs074::case(),
        hs076::case(),
        hs077::case(),
        hs080::case(),
        hs093::case(),
        hs100::case(),
        hs104::case(),
        hs113::case(),
    ]
}

fn solve(case: Case) -> (SolveResult, f64) {
    let mut s = Settings::default();
    s.print_level = 0;
    let mut solver = Solver::new(case.nlp, s).expect("valid problem");
    (solver.solve(), case.f_star)
}

/// The grading rule of hs-visible.md.
fn check(name: &str, r: &SolveResult, f_star: f64) {
    assert!(r.status.is_success(), "{name}: status {:?}", r.status);
    let tol = 1e-6 * f_star.abs().max(1.0);
    assert!(
        (r.objective - f_star).abs() <= tol,
        "{name}: f = {} but f* = {f_star} (tol {tol:e})",
        r.objective
    );
    assert!(
        r.constraint_violation <= 1e-6,
        "{name}: violation {:e}",
        r.constraint_violation
    );
}

macro_rules! hs_tests {
    ($($name:ident),*) => { $(
        #[test]
        fn $name() {
            let (r, f_star) = solve($name::case());
            check(stringify!($name), &r, f_star);
        }
    )* };
}

hs_tests!(
    hs001, hs003, hs004, hs006, hs007, hs009, hs010, hs011, hs012, hs014, hs015, hs018, hs021,
    hs024, hs026, hs028, hs029, hs031, hs034, hs035, hs038, hs039, hs040, hs042, hs043, hs048,
    hs051, hs056, hs060, hs063, hs065, hs071, hs074, hs076, hs077, hs080, hs093, hs100, hs104,
    hs113
);

/// Iteration counts against Ipopt 3.14 (MUMPS, default options): the target is to
/// be no worse on at least 80 % of the problems.
#[test]
fn iteration_parity() {
    let mut no_worse = 0;
    let mut total = 0;
    println!("{:8} {:>6} {:>6}  status", "problem", "ours", "ipopt");
    for case in all_cases() {
        let (name, ip) = (case.name, case.ipopt_iterations);
        let (r, _) = solve(case);
        total += 1;
        if r.status.is_success() && r.iterations <= ip {
            no_worse += 1;
        }
        println!("{name:8} {:>6} {:>6}  {:?}", r.iterations, ip, r.status);
    }
    println!("no worse than Ipopt on {no_worse}/{total}");
    assert!(
        no_worse as f64 >= 0.8 * total as f64,
        "only {no_worse}/{total} no worse than Ipopt"
    );
}

/// The watchdog (Ipopt's default trigger of 10 shortened steps never fires on these
/// small problems) started after every single shortened step: its provisional steps and
/// its returns to the stored point must still solve every problem to the graded
/// tolerance. With the inertia correction's memory (`perturbation_hold_max` = 8) no HS
/// path has a shortened step the watchdog acts on; with Ipopt's trial sequence (0,
/// the default) some paths have them: the watchdog must act there, and every
/// problem must be solved in both runs.
#[test]
fn watchdog_started_after_every_shortened_step_still_solves_every_problem() {
    let mut watchdog_steps = 0;
    for hold in [8, 0] {
        for case in all_cases() {
            let (name, f_star) = (case.name, case.f_star);
            let mut s = Settings::default();
            s.print_level = 0;
            s.keep_history = true;
            s.watchdog_shortened_iter_trigger = 1;
            s.perturbation_hold_max = hold;
            let r = Solver::new(case.nlp, s).expect("valid problem").solve();
            check(name, &r, f_star);
            if hold == 0 {
                watchdog_steps += r
                    .history
                    .iter()
                    .flatten()
                    .filter(|rec| rec.step_tag == polyfly_solver::StepTag::Watchdog)
                    .count();
            }
        }
    }
    assert!(watchdog_steps > 0, "the watchdog never took a step");
}

/// `linear_solver`: every other backend solves every problem to the graded
/// tolerance, with the objective of the default backend.
#[test]
fn every_linear_solver_backend_solves_every_problem_alike() {
    use polyfly_solver::LinearSolver;
    let reference: Vec<SolveResult> = all_cases().into_iter().map(|c| solve(c).0).collect();
    for backend in [
        LinearSolver::FaerAuto,
        LinearSolver::FaerSimplicial,
        LinearSolver::FaerSupernodal,
        LinearSolver::Dense,
    ] {
        let mut same_iterations = 0;
        for (case, r0) in all_cases().into_iter().zip(&reference) {
            let (name, f_star) = (case.name, case.f_star);
            let mut s = Settings::default();
            s.print_level = 0;
            s.linear_solver = backend;
            let r = Solver::new(case.nlp, s).expect("valid problem").solve();
            check(name, &r, f_star);
            assert!(
                (r.objective - r0.objective).abs() <= 1e-8 * r0.objective.abs().max(1.0),
                "{name} with {backend:?}: f = {} but {} with the default backend",
                r.objective,
                r0.objective
            );
            same_iterations += usize::from(r.iterations == r0.iterations);
        }
        // round-off may change a step somewhere, but not the typical iteration count
        assert!(
            same_iterations * 10 >= 8 * reference.len(),
            "{backend:?}: the same iteration count on only {same_iterations} problems"
        );
    }
}

/// Settings for the acceptable-termination tests: `tol` out of reach, so the solve
/// ends at the acceptable level.
fn acceptable_only() -> Settings {
    let mut s = Settings::default();
    s.print_level = 0;
    s.tol = 1e-300;
    s.acceptable_tol = 1e-3;
    s.acceptable_iter = 2;
    s
}

/// `acceptable_obj_change_tol`: a tight bound on the objective change between
/// iterations postpones acceptable termination.
#[test]
fn tight_acceptable_obj_change_tol_postpones_acceptable_termination() {
    let mut postponed = 0;
    for case in all_cases() {
        let name = case.name;
        let loose = Solver::new(case.nlp, acceptable_only()).unwrap().solve();
        let mut s = acceptable_only();
        s.acceptable_obj_change_tol = 1e-14;
        let tight = Solver::new(
            all_cases()
                .into_iter()
                .find(|c| c.name == name)
                .unwrap()
                .nlp,
            s,
        )
        .unwrap()
        .solve();
        assert!(
            tight.iterations >= loose.iterations,
            "{name}: {} iterations with the tight tolerance, {} without",
            tight.iterations,
            loose.iterations
        );
        postponed += usize::from(tight.iterations > loose.iterations);
    }
    assert!(
        postponed > 0,
        "the objective-change test never postponed termination"
    );
}

/// Solves every case with the default settings changed by `configure`, keeping the
/// iteration history.
fn solve_all(configure: impl Fn(&mut Settings)) -> Vec<(&'static str, SolveResult)> {
    all_cases()
        .into_iter()
        .map(|case| {
            let mut s = Settings::default();
            s.print_level = 0;
            s.keep_history = true;
            configure(&mut s);
            (
                case.name,
                Solver::new(case.nlp, s).expect("valid problem").solve(),
            )
        })
        .collect()
}

/// Whether two runs took different paths (another iteration count or other iterates).
fn paths_differ(a: &SolveResult, b: &SolveResult) -> bool {
    let key = |r: &SolveResult| -> Vec<(u64, u64, u64)> {
        r.history
            .iter()
            .flatten()
            .map(|h| {
                (
                    h.objective.to_bits(),
                    h.inf_pr.to_bits(),
                    h.inf_du.to_bits(),
                )
            })
            .collect()
    };
    a.iterations != b.iterations || key(a) != key(b)
}

/// `max_filter_resets` / `filter_reset_trigger`: a reset after every iteration with a
/// filter rejection changes the path somewhere, and every problem is still solved.
/// As for the watchdog, the path that has filter rejections needs Ipopt's trial
/// sequence of the inertia correction (`perturbation_hold_max` = 0); every problem
/// must be solved with the eager reset under both sequences. The paths compared are
/// those without centrality correctors (with them no HS path has a filter rejection
/// that the reset would act on).
#[test]
fn filter_reset_heuristic_changes_the_path_and_still_solves() {
    let eager_default = solve_all(|s| {
        s.max_filter_resets = 1000;
        s.filter_reset_trigger = 1;
    });
    for ((name, b), case) in eager_default.iter().zip(all_cases()) {
        check(name, b, case.f_star);
    }
    let off = solve_all(|s| {
        s.max_filter_resets = 0;
        s.perturbation_hold_max = 0;
        s.max_centrality_correctors = 0;
    });
    let eager = solve_all(|s| {
        s.max_filter_resets = 1000;
        s.filter_reset_trigger = 1;
        s.perturbation_hold_max = 0;
        s.max_centrality_correctors = 0;
    });
    let mut changed = 0;
    for (((name, a), (_, b)), case) in off.iter().zip(&eager).zip(all_cases()) {
        check(name, b, case.f_star);
        changed += usize::from(paths_differ(a, b));
    }
    assert!(changed > 0, "the filter was never reset");
}

/// `constr_mult_reset_threshold`: after a restoration phase (forced by
/// `start_with_resto`) the least-squares multipliers are dropped when they exceed
/// it; 0 means `constr_mult_init_max`, and a tiny threshold changes the path.
#[test]
fn constr_mult_reset_threshold_decides_the_multipliers_after_restoration() {
    let default = solve_all(|s| s.start_with_resto = true);
    let same = solve_all(|s| {
        s.start_with_resto = true;
        s.constr_mult_reset_threshold = s.constr_mult_init_max;
    });
    let tiny = solve_all(|s| {
        s.start_with_resto = true;
        s.constr_mult_reset_threshold = 1e-300;
    });
    let mut changed = 0;
    for (((name, a), (_, b)), (_, c)) in default.iter().zip(&same).zip(&tiny) {
        assert!(!paths_differ(a, b), "{name}: 0 is not constr_mult_init_max");
        changed += usize::from(paths_differ(a, c));
    }
    assert!(changed > 0, "the multiplier reset never mattered");
}

/// `crawl_reset_iters` at its most eager (the constraint multipliers re-estimated
/// after every step shorter than 0.99 that needed δw > 0): resets happen on the HS
/// set and change paths, and every problem still reaches its f*. Off by default.
#[test]
fn crawl_reset_reestimates_the_multipliers_and_every_problem_still_solves() {
    let default = solve_all(|_| {});
    let eager = solve_all(|s| {
        s.crawl_reset_iters = 1;
        s.crawl_step_max = 0.99;
    });
    let (mut resets, mut changed) = (0, 0);
    for (((name, a), (_, b)), case) in default.iter().zip(&eager).zip(all_cases()) {
        assert_eq!(a.stats.crawl_resets, 0, "{name}: off by default");
        check(name, b, case.f_star);
        resets += b.stats.crawl_resets;
        changed += usize::from(paths_differ(a, b));
    }
    println!("{resets} resets, {changed} paths changed");
    assert!(
        resets > 0 && changed > 0,
        "{resets} resets, {changed} paths changed"
    );
}

/// `residual_ratio_singular`: a threshold below what refinement reaches makes the
/// solver treat the KKT matrix as singular (more perturbation, more
/// factorizations); nothing panics.
#[test]
fn residual_ratio_singular_triggers_the_singular_treatment() {
    let default = solve_all(|_| {});
    let strict = solve_all(|s| s.residual_ratio_singular = 1e-300);
    let mut more = 0;
    for ((name, a), (_, b)) in default.iter().zip(&strict) {
        assert!(
            b.stats.n_factorizations >= a.stats.n_factorizations || b.iterations != a.iterations,
            "{name}"
        );
        more += usize::from(b.stats.n_factorizations > a.stats.n_factorizations);
    }
    assert!(more > 0, "the singular treatment never ran");
}

/// Inertia correction with a memory (`perturbation_hold_max`,
/// `unperturbed_probe_gap_max`): against Ipopt's trial sequence (every δw = 0
/// probe of a streak every third iteration, every decrease `κw⁻ · δw_last` tried
/// again after it failed) it takes fewer factorizations per iteration over the
/// HS set, and every problem is still solved. hs007 and hs065 keep needing a δw
/// of about the same size for many iterations (on the paths without centrality
/// correctors, which change them).
#[test]
fn inertia_correction_memory_saves_factorizations() {
    let ipopt_rule = solve_all(|s| {
        s.perturbation_hold_max = 0;
        s.unperturbed_probe_gap_max = 2;
        s.max_centrality_correctors = 0;
    });
    let memory = solve_all(|s| {
        s.perturbation_hold_max = 8;
        s.max_centrality_correctors = 0;
    });
    let (mut it0, mut fa0, mut it1, mut fa1) = (0, 0, 0, 0);
    for (((name, a), (_, b)), case) in ipopt_rule.iter().zip(&memory).zip(all_cases()) {
        check(name, a, case.f_star);
        check(name, b, case.f_star);
        it0 += a.iterations;
        fa0 += a.stats.n_factorizations;
        it1 += b.iterations;
        fa1 += b.stats.n_factorizations;
        if *name == "hs007" || *name == "hs065" {
            assert!(
                b.stats.n_factorizations < a.stats.n_factorizations,
                "{name}: {} factorizations with the memory, {} without",
                b.stats.n_factorizations,
                a.stats.n_factorizations
            );
        }
    }
    let (r0, r1) = (fa0 as f64 / it0 as f64, fa1 as f64 / it1 as f64);
    println!("factorizations per iteration: {r0:.3} (Ipopt's sequence) -> {r1:.3}");
    assert!(
        r1 < r0,
        "{r1} factorizations per iteration, {r0} without the memory"
    );
}

/// Symbolic analyses counted by [`CountingBackend`] (one test uses it).
static ANALYSES: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// The default backend, counting its symbolic analyses.
struct CountingBackend(Box<dyn polyfly_solver::linalg::KktSolver>);

impl polyfly_solver::linalg::KktSolver for CountingBackend {
    fn analyze(
        &mut self,
        dim: usize,
        rows: &[usize],
        cols: &[usize],
    ) -> Result<(), polyfly_solver::linalg::LinSolveError> {
        ANALYSES.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        self.0.analyze(dim, rows, cols)
    }
    fn factor(
        &mut self,
        values: &[f64],
    ) -> Result<polyfly_solver::linalg::Inertia, polyfly_solver::linalg::LinSolveError> {
        self.0.factor(values)
    }
    fn solve_in_place(
        &mut self,
        rhs: &mut [f64],
    ) -> Result<(), polyfly_solver::linalg::LinSolveError> {
        self.0.solve_in_place(rhs)
    }
    fn set_static_pivoting(
        &mut self,
        signs: &[i8],
        tolerance: f64,
        perturbation: f64,
    ) -> Result<bool, polyfly_solver::linalg::LinSolveError> {
        self.0.set_static_pivoting(signs, tolerance, perturbation)
    }
    fn perturbed_pivots(&self) -> usize {
        self.0.perturbed_pivots()
    }
}

fn counting_backend() -> Box<dyn polyfly_solver::linalg::KktSolver> {
    Box::new(CountingBackend(Settings::default().linear_solver.build()))
}

/// Solves with the counting backend; returns the result and the restoration
/// phases the observer saw (false → true transitions of the records' flag).
fn solve_counting<P: polyfly_solver::NlpProblem>(problem: P, s: Settings) -> (SolveResult, usize) {
    let phases = std::rc::Rc::new(std::cell::Cell::new(0usize));
    let last = std::rc::Rc::new(std::cell::Cell::new(false));
    let (p2, l2) = (phases.clone(), last.clone());
    let mut solver = Solver::with_linear_solver(problem, s, counting_backend).unwrap();
    solver.set_observer(move |rec: &polyfly_solver::IterationRecord| {
        if rec.restoration && !l2.get() {
            p2.set(p2.get() + 1);
        }
        l2.set(rec.restoration);
        std::ops::ControlFlow::Continue(())
    });
    ANALYSES.store(0, std::sync::atomic::Ordering::SeqCst);
    let r = solver.solve();
    (r, phases.get())
}

/// The restoration phases of one solve share one symbolic analysis of the
/// restoration KKT pattern: after the solver's own analysis (at construction, not
/// counted) at most one more happens, however many phases it runs, and the results
/// equal those of the default backend. The HS problems with rows run one phase
/// forced at the start (`start_with_resto`; hs015 then ends at another local
/// minimum either way); the Maros–Meszaros QP QBORE3D (visible `.nl` set) runs
/// five from its own start.
#[test]
fn restoration_phases_share_one_symbolic_analysis() {
    use polyfly_solver::ampl::{read_nl_file, AmplProblem};
    let quiet = |resto: bool| {
        let mut s = Settings::default();
        s.print_level = 0;
        s.start_with_resto = resto;
        s
    };
    let compare = |name: &str, reference: &SolveResult, r: &SolveResult, phases: usize| {
        let analyses = ANALYSES.load(std::sync::atomic::Ordering::SeqCst);
        assert_eq!(r.status, reference.status, "{name}");
        assert_eq!(r.iterations, reference.iterations, "{name}");
        assert_eq!(
            r.objective.to_bits(),
            reference.objective.to_bits(),
            "{name}"
        );
        assert!(
            analyses <= 1,
            "{name}: {analyses} symbolic analyses in {phases} restoration phases"
        );
    };
    for case in all_cases() {
        let name = case.name;
        let reference = {
            let c = all_cases().into_iter().find(|c| c.name == name).unwrap();
            Solver::new(c.nlp, quiet(true)).unwrap().solve()
        };
        let (r, phases) = solve_counting(case.nlp, quiet(true));
        compare(name, &reference, &r, phases);
    }
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/nl/mm_qbore3d.nl");
    let model = read_nl_file(&path).expect("the visible .nl file");
    let reference = Solver::new(AmplProblem::new(&model).unwrap(), quiet(false))
        .unwrap()
        .solve();
    let (r, phases) = solve_counting(AmplProblem::new(&model).unwrap(), quiet(false));
    assert!(r.status.is_success(), "qbore3d: {:?}", r.status);
    assert!(phases >= 2, "qbore3d ran {phases} restoration phases");
    compare("qbore3d", &reference, &r, phases);
}
