//! Interval enclosures: every value of the f64 code at points inside the input
//! intervals lies inside the interval result, for the operations the pose map uses.

use polyfly_ad::{Interval, Scalar};
use proptest::prelude::*;

/// A generic expression with every operation the quasi-static pose map uses
/// (products, quotients, square roots, reciprocals) and a few more.
fn expr<S: Scalar>(x: S, y: S, z: S) -> [S; 5] {
    let n = (x * x + y * y + z * z + 0.5).sqrt();
    [
        x * y - z / n,
        (y * y + 1e-5).sqrt().recip() * x,
        (x * 2.0 - y).abs() + z.sq(),
        x.sin() * y.cos() + z.atan(),
        (x * 0.3).exp() - (n + 1.0).ln() + y.powi(3),
    ]
}

proptest! {
    #[test]
    fn interval_results_enclose_point_results(
        c in prop::array::uniform3(-3.0f64..3.0),
        w in prop::array::uniform3(0.0f64..0.5),
        t in prop::array::uniform3(0.0f64..1.0),
    ) {
        let iv: [Interval; 3] = std::array::from_fn(|i| Interval::new(c[i] - w[i], c[i] + w[i]));
        let out = expr(iv[0], iv[1], iv[2]);
        let pt: [f64; 3] = std::array::from_fn(|i| c[i] - w[i] + 2.0 * w[i] * t[i]);
        let vals = expr(pt[0], pt[1], pt[2]);
        for (o, v) in out.iter().zip(vals) {
            prop_assert!(o.contains(v), "{v} not in [{}, {}]", o.lo, o.hi);
        }
    }
}

#[test]
fn out_of_domain_gives_the_whole_line() {
    let neg = Interval::new(-1.0, 1.0);
    assert_eq!(neg.sqrt(), Interval::WHOLE);
    assert_eq!(Interval::point(1.0) / neg, Interval::WHOLE);
    assert_eq!(neg.ln(), Interval::WHOLE);
    let r = Interval::new(2.0, 3.0).recip();
    assert!(r.contains(0.5) && r.contains(1.0 / 3.0) && r.lo > 0.3 && r.hi < 0.51);
}
