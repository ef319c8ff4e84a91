set terminal pngcairo size 1000,620 noenhanced font 'Sans,10'
set output 'docs/results/transmissibility_x.png'
set title 'Transmissibility along x'
set xlabel 'frequency (Hz)'
set ylabel 'transmissibility |a_floater / a_stator| (dB)'
set grid xtics ytics mxtics mytics
set key outside right top
set datafile missing 'NaN'
set logscale x
set format x '%g'
plot 'docs/results/transmissibility_x.dat' index 0 using 1:2 with points pt 7 ps 0.8 title 'tones (stepped sines, lock-in)', \
     'docs/results/transmissibility_x.dat' index 1 using 1:2 with lines lw 1.5 title 'analysis (mvip-analyze loop)', \
     'docs/results/transmissibility_x.dat' index 2 using 1:2 with lines lw 1.5 title 'log sweep (H1)'
