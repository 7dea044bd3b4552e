//! An episode as one self-contained web page (`assets/episode.html`): play
//! and pause, a step scrubber, the λ heat map with its colour bar, agent
//! toggles and the running reward, for one team or two side by side. It
//! loads nothing from the network: the script, the styles and the episode
//! are inline.
//!
//! The page replays λ from the positions as [`super::Replay`] does, with
//! the same table, so what it draws is the environment's λ. Opened with
//! `#step=K&probe=C1,C2,...` it seeks to step K through its own scrubber
//! and writes what it drew there (the pixel at each agent's cell and at
//! each probed cell, and its labels) into `<pre id="probe">` as JSON: the
//! browser test reads that back with headless Chromium's `--dump-dom`.

use anyhow::{Result, bail};
use serde_json::{Value, json};

use super::{AGENT_COLOURS, Film, OBSTACLE, heat_table};

const TEMPLATE: &str = include_str!("../../assets/episode.html");
const DATA_MARK: &str = "/*MVPM_EPISODE*/null";

/// The page of `films` (one panel each, same map and seed).
pub fn page(films: &[Film]) -> Result<String> {
    let Some(first) = films.first() else { bail!("no episode to show") };
    if films.iter().any(|f| f.obstacles != first.obstacles || f.shots.len() != first.shots.len()) {
        bail!("the teams side by side must play the same map for the same number of steps");
    }
    let data = json!({
        "heat": heat_table(),
        "agentColours": AGENT_COLOURS,
        "obstacle": OBSTACLE,
        "map": map_data(first),
        "films": films.iter().map(film_data).collect::<Vec<_>>(),
    });
    // `</` cannot end the script early: JSON allows `<\/`.
    let data = serde_json::to_string(&data)?.replace("</", "<\\/");
    if !TEMPLATE.contains(DATA_MARK) {
        bail!("the page template has lost its data mark");
    }
    Ok(TEMPLATE.replacen(DATA_MARK, &data, 1))
}

/// The map, and each free cell's footprint as a bit mask over the
/// (2r+1)² block around it, in hex (bit k is the block's k-th cell, row-major).
fn map_data(film: &Film) -> Value {
    let (h, w) = (film.height, film.width);
    let reach = film
        .footprints
        .iter()
        .enumerate()
        .flat_map(|(cell, cells)| {
            cells.iter().map(move |&c| {
                let (dr, dc) = ((c as usize / w).abs_diff(cell / w), (c as usize % w).abs_diff(cell % w));
                dr.max(dc)
            })
        })
        .max()
        .unwrap_or(0);
    let side = 2 * reach + 1;
    let masks: Vec<String> = film
        .footprints
        .iter()
        .enumerate()
        .map(|(cell, cells)| {
            let mut bits = vec![false; side * side];
            for &c in cells {
                let dr = (c as usize / w) + reach - cell / w;
                let dc = (c as usize % w) + reach - cell % w;
                bits[dr * side + dc] = true;
            }
            hex_of_bits(&bits)
        })
        .collect();
    let obstacles: String = film.obstacles.iter().map(|&o| if o { '1' } else { '0' }).collect();
    json!({ "height": h, "width": w, "obstacles": obstacles, "reach": reach, "footprints": masks })
}

/// Bits as hex digits, four bits a digit, bit 0 the lowest of the last digit.
fn hex_of_bits(bits: &[bool]) -> String {
    let digits = bits.len().div_ceil(4);
    (0..digits)
        .rev()
        .map(|d| {
            let nibble =
                (0..4).filter(|&b| bits.get(d * 4 + b) == Some(&true)).fold(0u32, |n, b| n | (1 << b));
            char::from_digit(nibble, 16).unwrap_or('0')
        })
        .collect()
}

fn film_data(film: &Film) -> Value {
    let column = |f: &dyn Fn(&super::Shot) -> Value| film.shots.iter().map(f).collect::<Vec<_>>();
    // Three decimals are more than the page prints; they keep it small.
    let round = |x: f64| (x * 1000.0).round() / 1000.0;
    json!({
        "label": film.label,
        "seed": film.seed,
        "horizon": film.horizon,
        "lambdaMax": film.lambda_max,
        "lambdaTable": film.lambda_table,
        "t": column(&|s| json!(s.t)),
        "agents": column(&|s| json!(s.agents)),
        "total": column(&|s| json!(round(s.total))),
        "coverage": column(&|s| json!(round(s.coverage))),
        "intruders": column(&|s| json!(s.intruders)),
        "catches": column(&|s| json!(s.catches)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn footprint_masks_are_hex_with_bit_zero_lowest() {
        assert_eq!(hex_of_bits(&[true, false, false, false, true]), "11");
        assert_eq!(hex_of_bits(&[false; 9]), "000");
        assert_eq!(hex_of_bits(&[true; 9]), "1ff");
    }

    #[test]
    fn the_page_holds_its_episode_and_nothing_from_outside() {
        let args = crate::EnvArgs::for_map(std::path::PathBuf::from("map1"), 2);
        let mut env = args.build_env().expect("two agents on map1");
        let mut policy = baselines_classic::policy(mvpm_policy::ClassicAlgorithm::Greedy);
        let film = Film::record(&mut env, policy.as_mut(), 3).expect("an episode plays");
        let page = page(&[film]).expect("a page");
        assert!(!page.contains(DATA_MARK));
        assert!(page.contains("\"label\":\"greedy\""));
        for outside in ["http://", "https://", "src=", "@import"] {
            assert!(!page.contains(outside), "the page refers outside itself ({outside})");
        }
    }
}
