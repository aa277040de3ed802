//! The settings a benchmark varies (`--ablation KEY=V1,V2,...`, the paper's Tables II
//! and III) and the variants they make: the cartesian product of the axes.

use std::fmt;
use std::str::FromStr;

use crate::plan::PlanOptions;
use crate::scene::VelocityInit;

/// The ablation of the paper's Table II: the weight α_g of the proximity-to-guess cost,
/// against the paper's 5.
pub const TABLE_2_ABLATION: &str = "guess-weight=0,1,5";

/// The ablation of the paper's Table III: the velocity initialisation on against off
/// (the reference is the last value, so the summary gives the change of `on`).
pub const TABLE_3_ABLATION: &str = "velocity-init=on,off";

/// What an ablation axis varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AblationKey {
    /// `guess-weight`: `planner.guess_weight` (α_g).
    GuessWeight,
    /// `time-weight`: `planner.time_weight` (α_to).
    TimeWeight,
    /// `velocity-init`: the velocity initialisation of the guess.
    VelocityInit,
    /// `duals`: the Clarabel warm start of the OBCA multipliers, or cold duals.
    Duals,
}

impl AblationKey {
    /// Every key, in the order of the messages.
    pub const ALL: [AblationKey; 4] = [
        AblationKey::GuessWeight,
        AblationKey::TimeWeight,
        AblationKey::VelocityInit,
        AblationKey::Duals,
    ];

    /// The command-line spelling (`guess-weight`, `time-weight`, `velocity-init`, `duals`).
    pub fn name(self) -> &'static str {
        match self {
            AblationKey::GuessWeight => "guess-weight",
            AblationKey::TimeWeight => "time-weight",
            AblationKey::VelocityInit => "velocity-init",
            AblationKey::Duals => "duals",
        }
    }

    /// The key of a command-line spelling.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }
}

impl fmt::Display for AblationKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One value of an ablation axis: what a variant changes in the plan options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Setting {
    /// `planner.guess_weight` (α_g) overridden.
    GuessWeight(f64),
    /// `planner.time_weight` (α_to) overridden.
    TimeWeight(f64),
    /// Velocity initialisation of the guess; `None` = the scene's own rule (`on`).
    VelocityInit(Option<VelocityInit>),
    /// OBCA multipliers start at 0 (`cold`, `true`) instead of the Clarabel warm start
    /// (`warm`, `false`).
    ColdDuals(bool),
}

impl Setting {
    /// Applies the setting to plan options.
    pub fn apply(self, opts: &mut PlanOptions) {
        match self {
            Setting::GuessWeight(w) => opts.guess_weight = Some(w),
            Setting::TimeWeight(w) => opts.time_weight = Some(w),
            Setting::VelocityInit(v) => opts.velocity_init = v,
            Setting::ColdDuals(c) => opts.cold_duals = c,
        }
    }

    /// The weight of a weight setting (`None` for the others).
    pub fn weight(self) -> Option<f64> {
        match self {
            Setting::GuessWeight(w) | Setting::TimeWeight(w) => Some(w),
            _ => None,
        }
    }
}

/// One axis of an ablation study, parsed from `KEY=V1,V2,...`: the key and the values
/// in the order given (the last one is the reference of the summaries).
#[derive(Debug, Clone, PartialEq)]
pub struct Ablation {
    /// What the axis varies.
    pub key: AblationKey,
    /// Each value's label as written and its setting.
    pub values: Vec<(String, Setting)>,
}

impl Ablation {
    /// The keys `KEY=V1,V2,...` accepts, for messages.
    pub const KEYS: &'static str = "guess-weight, time-weight, velocity-init, duals";

    /// Parses `KEY=V1,V2,...`. A number is not range-checked here (a negative weight
    /// parses; [`Ablation::invalid_value`] names it).
    pub fn parse(text: &str) -> Result<Self, String> {
        let keys = Self::KEYS;
        let (key, list) = text
            .split_once('=')
            .ok_or_else(|| format!("expected KEY=V1,V2,... with KEY one of {keys}"))?;
        let key = AblationKey::from_name(key.trim())
            .ok_or_else(|| format!("unknown key `{}`; known: {keys}", key.trim()))?;
        let mut values = Vec::new();
        for word in list.split(',').map(str::trim) {
            if word.is_empty() {
                return Err(format!("`{key}` has an empty value in `{list}`"));
            }
            let number = || {
                word.parse::<f64>()
                    .map_err(|_| format!("`{key}` value `{word}` is not a number"))
            };
            let setting = match key {
                AblationKey::GuessWeight => Setting::GuessWeight(number()?),
                AblationKey::TimeWeight => Setting::TimeWeight(number()?),
                AblationKey::VelocityInit => Setting::VelocityInit(match word {
                    "on" => None,
                    "off" | "zero" => Some(VelocityInit::Zero),
                    "code" => Some(VelocityInit::Code),
                    "paper" => Some(VelocityInit::Paper),
                    _ => {
                        return Err(format!(
                            "`velocity-init` value `{word}`: expected on, off, code, paper or zero"
                        ))
                    }
                }),
                AblationKey::Duals => Setting::ColdDuals(match word {
                    "warm" => false,
                    "cold" => true,
                    _ => return Err(format!("`duals` value `{word}`: expected warm or cold")),
                }),
            };
            values.push((word.to_string(), setting));
        }
        Ok(Ablation { key, values })
    }

    /// The first value that is out of range (a weight that is not a finite number
    /// ≥ 0), as `KEY=LABEL`.
    pub fn invalid_value(&self) -> Option<String> {
        self.values.iter().find_map(|(label, setting)| {
            setting
                .weight()
                .filter(|w| !(w.is_finite() && *w >= 0.0))
                .map(|_| format!("{}={label}", self.key))
        })
    }
}

impl FromStr for Ablation {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Ablation::parse(s)
    }
}

/// One variant of a benchmark: one value of every ablation axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// `guess-weight=0 velocity-init=off`, or empty without ablations.
    pub label: String,
    /// The settings to apply, one per axis.
    pub settings: Vec<Setting>,
}

impl Variant {
    /// The variant of a benchmark without ablations: no label, no setting.
    pub fn plain() -> Self {
        Variant {
            label: String::new(),
            settings: Vec::new(),
        }
    }

    /// Applies every setting, in axis order, to plan options.
    pub fn apply(&self, opts: &mut PlanOptions) {
        for s in &self.settings {
            s.apply(opts);
        }
    }

    /// The cartesian product of the axes, the first axis outermost; one plain variant
    /// without axes.
    pub fn product(axes: &[Ablation]) -> Vec<Variant> {
        let mut out = vec![Variant::plain()];
        for axis in axes {
            let mut next = Vec::new();
            for v in &out {
                for (label, setting) in &axis.values {
                    let mut settings = v.settings.clone();
                    settings.push(*setting);
                    let item = format!("{}={label}", axis.key);
                    next.push(Variant {
                        label: if v.label.is_empty() {
                            item
                        } else {
                            format!("{} {item}", v.label)
                        },
                        settings,
                    });
                }
            }
            out = next;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_keeps_the_order_and_the_labels() {
        let a = Ablation::parse("velocity-init=on, off,paper").unwrap();
        assert_eq!(a.key, AblationKey::VelocityInit);
        let labels: Vec<&str> = a.values.iter().map(|(l, _)| l.as_str()).collect();
        assert_eq!(labels, ["on", "off", "paper"]);
        assert_eq!(
            a.values[1].1,
            Setting::VelocityInit(Some(VelocityInit::Zero))
        );
        assert!(Ablation::parse("wind=1")
            .unwrap_err()
            .contains("unknown key `wind`"));
        assert!(Ablation::parse("duals=hot").unwrap_err().contains("hot"));
        assert!(Ablation::parse("guess-weight=1,")
            .unwrap_err()
            .contains("empty"));
        assert_eq!(
            Ablation::parse("time-weight=1,-2").unwrap().invalid_value(),
            Some("time-weight=-2".to_string())
        );
    }

    #[test]
    fn the_product_puts_the_first_axis_outermost() {
        let axes = [
            Ablation::parse("guess-weight=0,5").unwrap(),
            Ablation::parse("duals=warm,cold").unwrap(),
        ];
        let labels: Vec<String> = Variant::product(&axes)
            .into_iter()
            .map(|v| v.label)
            .collect();
        assert_eq!(
            labels,
            [
                "guess-weight=0 duals=warm",
                "guess-weight=0 duals=cold",
                "guess-weight=5 duals=warm",
                "guess-weight=5 duals=cold"
            ]
        );
        assert_eq!(Variant::product(&[]), vec![Variant::plain()]);
        let mut opts = PlanOptions::default();
        Variant::product(&axes)[3].apply(&mut opts);
        assert_eq!(opts.guess_weight, Some(5.0));
        assert!(opts.cold_duals);
    }
}
