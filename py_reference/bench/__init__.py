"""Run time against error: `python -m py_reference bench` renders every method at a sweep of
quality settings, times the GPU work of each frame, measures its error against a
converged reference of the same look and writes tables, a plot and the results JSON.

    clock.py           which clock to trust on this driver (timer queries or finish + wall)
    gpu_chain.py       GPU-resident passes: inputs uploaded once, nothing read back while timed
    screen_methods.py  the screen-space methods (the project's, GPU Gems, three.js, pmndrs)
    march_methods.py   the ray-marching variants
    calibration.py     the cost of one bilinear tap on this driver
    metrics.py         RMSE, PSNR, max error, FLIP
    pareto.py          the error-against-time front
    report.py          CSV, JSON, markdown and the PNG plot
    run.py             the sweep and the command line
"""
