//! What the compensator suites share: the compensators they try, on the paper's coil (0.044 kg,
//! 0.8 N/A) against the 0.4 N Stribeck map, and the PID they are added to.

/// Defines `t`, `h` (the period), `config` (the PID's gains), `pid`, `limits`, `map`, `feedforward`,
/// `observer`, `lugre` and `dither` (each built for `h`; those with a period also as `*_at(period)`)
/// for the scalar type `T` in scope (with `stiction_controllers::*` imported).
macro_rules! coil_fixtures {
    () => {
        fn t(x: f64) -> T {
            x as T
        }

        /// The period every fixture is built for: 1 ms.
        fn h() -> Period<T> {
            Period::new(t(1e-3)).unwrap()
        }

        fn config() -> PidConfig<T> {
            PidConfig::new(t(2600.0), t(1.1e5), t(20.7))
        }

        // The contract suite builds its PIDs for a period of its choice (`pid_at`).
        #[allow(dead_code)]
        fn pid() -> Pid<T> {
            pid_at(h())
        }

        fn pid_at(period: Period<T>) -> Pid<T> {
            Pid::new(config(), period).unwrap()
        }

        fn limits() -> Limits<T> {
            Limits::symmetric(t(3.0)).unwrap()
        }

        fn map() -> FrictionMap<T> {
            FrictionMap::stribeck(t(0.4), t(0.6), t(1e-3), t(0.16))
        }

        fn feedforward() -> FrictionFeedforward<T> {
            let config =
                FeedforwardConfig { mass: t(0.044), ..FeedforwardConfig::new(map(), t(0.8)) };
            FrictionFeedforward::new(config).unwrap()
        }

        fn observer() -> DisturbanceObserver<T> {
            observer_at(h())
        }

        fn observer_at(period: Period<T>) -> DisturbanceObserver<T> {
            let config = DisturbanceObserverConfig::new(t(0.044), t(0.8), t(500.0));
            DisturbanceObserver::new(config, period).unwrap()
        }

        fn lugre() -> LuGreObserver<T> {
            lugre_at(h())
        }

        fn lugre_at(period: Period<T>) -> LuGreObserver<T> {
            let config = LuGreObserverConfig::new(map(), t(4e4), t(41.9), t(100.0), t(0.8));
            LuGreObserver::new(config, period).unwrap()
        }

        fn dither() -> Dither<T> {
            dither_at(h())
        }

        fn dither_at(period: Period<T>) -> Dither<T> {
            Dither::new(DitherConfig::new(t(0.5), t(100.0)), period).unwrap()
        }
    };
}
