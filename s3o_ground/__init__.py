"""s3o_ground: binds symbolic plans to base poses and runs the TAMP search (the paper's Sec. V).

Public API: `GroundingContext.load(folder)` / `.from_spaces(optimise(...))` (context),
`plan_tamp(ctx, method, backend, n_plans, iterations, budget_s, seed, workers)` and
`METHODS` (tamp), `GroundedPlan` (plan, `s3o-plan/1`), `SequenceObjective` (utility, Eq. 2-3),
`grop_star` / `grop` / `petlon` (samplers), `samples_figure` (figures, Fig. 4), and the
`s3o-ground` command (cli). Imports only `s3o_compile`; `cma` only in `cmaes`.
"""
