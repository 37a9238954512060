# Figure 3 of the paper reproduced: head height over time, generation 0's best vs the final best,
# both groups (the representative seed of each). Data: DIR/data/fig3-GROUP-{initial,final}.dat.
# Usage: gnuplot -e "dir='out/paper'" scripts/plot_head.gp
if (!exists("dir")) dir = 'out/paper'
set terminal pngcairo size 900,560 font "sans,12" noenhanced
set output dir.'/fig3-head.png'
set title 'Figure 3: head height during the fall'
set xlabel 'time (s)'
set ylabel 'height of the head link origin (neck joint, m)'
set key top right
set grid lc rgb '#dddddd'
set yrange [0:*]
d = dir.'/data/fig3-'
plot d.'elderly-65-85-initial.dat' using 1:2 with lines lw 2 dt 2 lc rgb '#c0392b' title 'elderly, generation 0 best', \
     d.'elderly-65-85-final.dat' using 1:2 with lines lw 2.5 lc rgb '#c0392b' title 'elderly, final best', \
     d.'adult-30-50-initial.dat' using 1:2 with lines lw 2 dt 2 lc rgb '#2471a3' title 'adult, generation 0 best', \
     d.'adult-30-50-final.dat' using 1:2 with lines lw 2.5 lc rgb '#2471a3' title 'adult, final best'
