"""Run time against error: `python -m py_reference bench` renders every method at a sweep of
quality settings, times the GPU work of each frame, measures its error against a
converged reference of the same look and writes tables, a plot and the results JSON.

    clock.py           which clock to trust on this driver (timer queries or finish + wall)
    gpu_chain.py       GPU-resident passes: inputs uploaded once, nothing read back while timed;
                       graph_steps, which draws frames.py's records on resident textures
    screen_steps.py    one frame of screen-space rays as steps, and the blur's converged look
    screen_methods.py  the screen-space cases (the project's through the graph, GPU Gems, the
                       polar integral)
    peer_methods.py    three.js's, Unreal's and pmndrs's god rays, each with its look
    march_methods.py   the ray-marching variants and froxel grids, through the graph
    froxel_study.py    the froxel grid's own tables
    polar_steps.py     the polar integral's passes (a benchmark method, not a manifest pass)
    upsample_floor.py  the error reduced-resolution rays keep however many taps they take
    pairing.py         paired timing: cases between shared baseline draws, the median of the pairs' ratios, its interval
    timing.py          a group's cases timed in pairs, and the drift checks
    cpu_share.py       how much of the machine other processes took while a group was timed
    busy_core.py       a spinning process beside a run (bench --busy-core: the loaded check)
    fingerprint.py     what a run's errors depend on, file by file (bench --errors-from takes them only if all agree)
    verify.py          bench --verify: replay committed cases, fail on a ratio outside its widened interval
    compare.py         bench-compare: two runs' targets and ratios side by side
    figures.py         the figures the article's text quotes, derived from the results
    calibration.py     the cost of one bilinear tap on this driver
    metrics.py         RMSE, PSNR, max error, FLIP
    pareto.py          the error-against-time front
    targets.py         the groups, fronts and targets (speed-ups with intervals) of a run
    report.py          CSV and JSON, and every output written whole
    report_markdown.py the markdown tables
    report_plot.py     the error-against-time PNG
    run.py             the sweep and the command line
"""
