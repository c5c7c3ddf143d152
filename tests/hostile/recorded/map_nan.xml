<Trial>
  <Lines>
    <Line x1="0" y1="0" x2="4" y2="0" />
    <Line x1="0" y1="1" x2="nan" y2="1" />
  </Lines>
</Trial>
