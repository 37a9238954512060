# Figure 2 of the paper reproduced: best damage per generation, mean over seeds with a +-1 sd
# band, both groups. Data: DIR/data/fig2-GROUP.dat (scripts/paper_report.py).
# Usage: gnuplot -e "dir='out/paper'" scripts/plot_damage.gp
if (!exists("dir")) dir = 'out/paper'
set terminal pngcairo size 900,560 font "sans,12" noenhanced
set output dir.'/fig2-damage.png'
set title 'Figure 2: best damage per generation (mean over seeds, band = 1 sd)'
set xlabel 'generation'
set ylabel 'damage D of the best individual (N, weighted)'
set key top right
set grid lc rgb '#dddddd'
set style fill transparent solid 0.22 noborder
e = dir.'/data/fig2-elderly-65-85.dat'
a = dir.'/data/fig2-adult-30-50.dat'
plot e using 1:($2-$3):($2+$3) with filledcurves lc rgb '#c0392b' notitle, \
     a using 1:($2-$3):($2+$3) with filledcurves lc rgb '#2471a3' notitle, \
     e using 1:2 with lines lw 2.5 lc rgb '#c0392b' title 'elderly (65-85 y)', \
     a using 1:2 with lines lw 2.5 lc rgb '#2471a3' title 'adult (30-50 y)'
