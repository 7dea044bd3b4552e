//! The shipped maps are the SPEC's rectangles, and they load.

use env_grid::Grid;

type Rect = (usize, usize, usize, usize);

fn from_rects(obstacles: &[Rect], doors: &[Rect]) -> Vec<bool> {
    let mut blocked = vec![false; 50 * 50];
    let mut paint = |rects: &[Rect], value: bool| {
        for &(r0, c0, r1, c1) in rects {
            for r in r0..=r1 {
                for c in c0..=c1 {
                    blocked[r * 50 + c] = value;
                }
            }
        }
    };
    paint(obstacles, true);
    paint(doors, false);
    blocked
}

fn load(name: &str) -> Grid {
    let path = format!("{}/../../maps/{name}.txt", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("map file exists");
    Grid::parse(&text, &path).expect("map is valid")
}

#[test]
fn map1_is_barrier_free() {
    let grid = load("map1");
    assert_eq!((grid.height(), grid.width(), grid.n_free()), (50, 50, 2500));
}

#[test]
fn map2_has_the_complex_obstacles() {
    let grid = load("map2");
    let expected = from_rects(
        &[
            (5, 6, 14, 11),
            (5, 18, 8, 33),
            (14, 22, 27, 26),
            (20, 6, 23, 18),
            (32, 5, 44, 9),
            (38, 14, 41, 30),
            (12, 37, 19, 44),
            (28, 33, 35, 37),
            (30, 40, 33, 47),
            (44, 36, 46, 47),
            (40, 44, 43, 47),
        ],
        &[],
    );
    assert_eq!(grid.obstacles(), &expected[..]);
    assert_eq!(grid.n_free(), 1933);
}

#[test]
fn map3_has_six_connected_rooms() {
    let grid = load("map3");
    let expected = from_rects(
        &[(24, 0, 24, 49), (0, 16, 49, 16), (0, 33, 49, 33)],
        &[
            (24, 6, 24, 9),
            (24, 23, 24, 26),
            (24, 40, 24, 43),
            (10, 16, 13, 16),
            (36, 16, 39, 16),
            (10, 33, 13, 33),
            (36, 33, 39, 33),
        ],
    );
    assert_eq!(grid.obstacles(), &expected[..]);
    assert_eq!(grid.n_free(), 2380);
}
