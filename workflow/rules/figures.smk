# One render rule per implemented figure (each has its own report caption), and one target rule
# per figure (fig1 ... s15) that asks for its PNG/PDF, or only its summary while the figure
# module is missing.

for _fig in FIGURES:
    if _fig in IMPLEMENTED:

        rule:
            name:
                f"render_{_fig}"
            input:
                f"results/{_fig}/summary.nc",
            output:
                png=report(f"results/{_fig}/{_fig}.png",
                           caption=f"../report/{_fig}.rst",
                           category="Figures",
                           subcategory=_fig),
                pdf=f"results/{_fig}/{_fig}.pdf",
            params:
                figure=_fig,
            log:
                f"results/logs/{_fig}/render.log",
            benchmark:
                f"results/benchmarks/{_fig}/render.tsv"
            threads: 1
            resources:
                mem_mb=cluster.FIGURE_MEM_MB,
                runtime=cluster.FIGURE_RUNTIME_MIN,
            group:
                "figure"
            script:
                "../scripts/render_figure.py"

    rule:
        name:
            _fig
        input:
            figure_targets(_fig),
        localrule: True
