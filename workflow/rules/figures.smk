# One render rule per implemented figure (each has its own report caption), and one target rule
# per figure (fig1 ... s15) that asks for its PNG/PDF, or only its summary while the figure
# module is missing. Figures with panels drawn from whole trajectories (snapshots, kymographs,
# distributions: woundheal.figures.fields.FIELDS) first reduce those trajectories to
# results/<figure>/fields.nc, so rendering reads two small files.


def field_inputs(figure):
    """Trajectories of the figure's field sweeps (all replicates of each of their points)."""
    sweeps = set(field_sweeps(figure))
    g = GRIDS[figure]
    rids = dict.fromkeys(g[g["sweep"].isin(sweeps)]["run_id"])
    return [p for r in rids for p in run_files(r)]


rule figure_fields:
    input:
        lambda w: field_inputs(w.figure),
    output:
        "results/{figure}/fields.nc",
    params:
        table=lambda w: figure_rows(w.figure),
    log:
        "results/logs/{figure}/fields.log",
    benchmark:
        "results/benchmarks/{figure}/fields.tsv"
    threads: 1
    resources:
        mem_mb=cluster.FIELDS_MEM_MB,
        runtime=cluster.FIELDS_RUNTIME_MIN,
    group:
        "figure"
    script:
        "../scripts/figure_fields.py"


for _fig in FIGURES:
    if _fig in IMPLEMENTED:

        rule:
            name:
                f"render_{_fig}"
            input:
                summary=f"results/{_fig}/summary.nc",
                fields=[f"results/{_fig}/fields.nc"] if field_sweeps(_fig) else [],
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
