set terminal pngcairo size 1000,620 noenhanced font 'Sans,10'
set output 'docs/results/allocation_power.png'
set title 'Allocation power, 1 s of CALIBRATE (six axes)'
set xlabel 'time (s)'
set ylabel 'sum I^2 (A^2)'
set grid xtics ytics mxtics mytics
set key outside right top
set datafile missing 'NaN'
plot 'docs/results/allocation_power.dat' index 0 using 1:2 with lines lw 1.5 title 'minimum energy', \
     'docs/results/allocation_power.dat' index 1 using 1:2 with lines lw 1.5 title 'min-max current'
