set terminal pngcairo size 1000,620 noenhanced font 'Sans,10'
set output 'docs/results/noise_spectrum_y.png'
set title 'Floater y acceleration spectrum in ISOLATE (Fig. 12)'
set xlabel 'frequency (Hz)'
set ylabel 'amplitude (ug)'
set grid xtics ytics mxtics mytics
set key outside right top
set datafile missing 'NaN'
set logscale x
set format x '%g'
set logscale y
plot 'docs/results/noise_spectrum_y.dat' index 0 using 1:2 with lines lw 1.5 title 'y'
