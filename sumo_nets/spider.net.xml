<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:58:31.906059+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="6"/>
        <spider.circle-number value="4"/>
        <spider.space-radius value="100"/>
        <spider.omit-center value="true"/>
    </spider_network>

    <output>
        <output-file value="spider.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
        <default.junctions.type value="traffic_light"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="400.00,346.41" convBoundary="0.00,0.00,800.00,692.82" origBoundary="-400.00,-346.41,400.00,346.41" projParameter="!"/>

    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.75" length="5.88" shape="506.00,351.21 504.49,351.39 503.18,351.91 502.06,352.79 501.15,354.01"/>
        <lane id=":B1_0_1" index="1" speed="8.31" length="9.24" shape="506.00,348.01 503.62,348.29 501.56,349.11 499.81,350.49 498.38,352.41"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="9.63" length="12.60" shape="506.00,348.01 502.76,347.63 499.94,346.51 497.56,344.63 495.61,342.01"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.75" length="5.88" shape="501.15,338.81 502.06,340.03 503.18,340.91 504.49,341.43 506.00,341.61"/>
        <lane id=":B1_3_1" index="1" speed="8.31" length="9.24" shape="498.38,340.41 499.81,342.33 501.56,343.71 503.62,344.53 506.00,344.81"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="9.62" length="3.02" shape="498.38,340.41 499.58,343.18"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="9.62" length="9.58" shape="499.58,343.18 499.68,343.41 500.12,346.41 499.68,349.41 498.38,352.41"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.75" length="5.88" shape="492.84,349.21 493.45,347.81 493.65,346.41 493.45,345.01 492.84,343.61"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="10.78" length="15.96" shape="492.84,349.21 495.31,345.89 498.33,343.51 501.89,342.09 506.00,341.61"/>
        <lane id=":B1_7_1" index="1" speed="9.63" length="12.60" shape="495.61,350.81 497.56,348.19 499.94,346.31 502.76,345.19 506.00,344.81"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.75" length="5.88" shape="448.85,440.61 447.94,439.39 446.82,438.51 445.51,437.99 444.00,437.81"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="10.78" length="15.96" shape="448.85,440.61 447.20,436.81 446.65,433.01 447.20,429.21 448.85,425.41"/>
        <lane id=":B2_1_1" index="1" speed="9.63" length="12.60" shape="451.62,439.01 450.32,436.01 449.88,433.01 450.32,430.01 451.62,427.01"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.75" length="5.88" shape="457.16,430.21 456.55,431.61 456.35,433.01 456.55,434.41 457.16,435.81"/>
        <lane id=":B2_3_1" index="1" speed="8.31" length="9.24" shape="454.39,428.61 453.44,430.81 453.12,433.01 453.44,435.21 454.39,437.41"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="9.63" length="3.02" shape="454.39,428.61 452.59,431.04"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="9.63" length="9.58" shape="452.59,431.04 452.44,431.24 450.06,433.11 447.24,434.24 444.00,434.61"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.75" length="5.88" shape="444.00,428.21 445.51,428.03 446.82,427.51 447.94,426.63 448.85,425.41"/>
        <lane id=":B2_6_1" index="1" speed="8.31" length="9.24" shape="444.00,431.41 446.38,431.13 448.44,430.31 450.19,428.93 451.62,427.01"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.62" length="12.60" shape="444.00,431.41 447.24,431.79 450.06,432.91 452.44,434.79 454.39,437.41"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.75" length="5.88" shape="356.00,437.81 354.49,437.99 353.18,438.51 352.06,439.39 351.15,440.61"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="10.78" length="15.96" shape="356.00,437.81 351.89,437.34 348.33,435.91 345.31,433.54 342.84,430.21"/>
        <lane id=":B3_1_1" index="1" speed="9.63" length="12.60" shape="356.00,434.61 352.76,434.24 349.94,433.11 347.56,431.24 345.61,428.61"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.75" length="5.88" shape="351.15,425.41 352.06,426.63 353.18,427.51 354.49,428.03 356.00,428.21"/>
        <lane id=":B3_3_1" index="1" speed="8.31" length="9.24" shape="348.38,427.01 349.81,428.93 351.56,430.31 353.62,431.13 356.00,431.41"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="9.63" length="12.60" shape="348.38,427.01 349.68,430.01 350.12,433.01 349.68,436.01 348.38,439.01"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.75" length="5.88" shape="342.84,435.81 343.45,434.41 343.65,433.01 343.45,431.61 342.84,430.21"/>
        <lane id=":B3_6_1" index="1" speed="8.31" length="9.24" shape="345.61,437.41 346.56,435.21 346.88,433.01 346.56,430.81 345.61,428.61"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="9.62" length="3.02" shape="345.61,437.41 347.41,434.98"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="9.62" length="9.58" shape="347.41,434.98 347.56,434.79 349.94,432.91 352.76,431.79 356.00,431.41"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.75" length="5.88" shape="298.85,354.01 297.94,352.79 296.82,351.91 295.51,351.39 294.00,351.21"/>
        <lane id=":B4_0_1" index="1" speed="8.31" length="9.24" shape="301.62,352.41 300.19,350.49 298.44,349.11 296.38,348.29 294.00,348.01"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="9.62" length="3.02" shape="301.62,352.41 300.42,349.64"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="9.62" length="9.58" shape="300.42,349.64 300.32,349.41 299.88,346.41 300.32,343.41 301.62,340.41"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="6.75" length="5.88" shape="307.16,343.61 306.55,345.01 306.35,346.41 306.55,347.81 307.16,349.21"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="10.78" length="15.96" shape="307.16,343.61 304.69,346.93 301.67,349.31 298.11,350.73 294.00,351.21"/>
        <lane id=":B4_4_1" index="1" speed="9.63" length="12.60" shape="304.39,342.01 302.44,344.63 300.06,346.51 297.24,347.63 294.00,348.01"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="6.75" length="5.88" shape="294.00,341.61 295.51,341.43 296.82,340.91 297.94,340.03 298.85,338.81"/>
        <lane id=":B4_6_1" index="1" speed="8.31" length="9.24" shape="294.00,344.81 296.38,344.53 298.44,343.71 300.19,342.33 301.62,340.41"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="9.63" length="12.60" shape="294.00,344.81 297.24,345.19 300.06,346.31 302.44,348.19 304.39,350.81"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.75" length="5.88" shape="356.00,264.61 354.49,264.79 353.18,265.31 352.06,266.19 351.15,267.41"/>
        <lane id=":B5_0_1" index="1" speed="8.31" length="9.24" shape="356.00,261.41 353.62,261.69 351.56,262.51 349.81,263.89 348.38,265.81"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="9.63" length="12.60" shape="356.00,261.41 352.76,261.03 349.94,259.91 347.56,258.03 345.61,255.41"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="6.75" length="5.88" shape="351.15,252.21 352.06,253.43 353.18,254.31 354.49,254.83 356.00,255.01"/>
        <lane id=":B5_3_1" index="1" speed="8.31" length="9.24" shape="348.38,253.81 349.81,255.73 351.56,257.11 353.62,257.93 356.00,258.21"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="9.62" length="3.02" shape="348.38,253.81 349.58,256.58"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="9.62" length="9.58" shape="349.58,256.58 349.68,256.81 350.12,259.81 349.68,262.81 348.38,265.81"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="6.75" length="5.88" shape="342.84,262.61 343.45,261.21 343.65,259.81 343.45,258.41 342.84,257.01"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="10.78" length="15.96" shape="342.84,262.61 345.31,259.29 348.33,256.91 351.89,255.49 356.00,255.01"/>
        <lane id=":B5_7_1" index="1" speed="9.63" length="12.60" shape="345.61,264.21 347.56,261.59 349.94,259.71 352.76,258.59 356.00,258.21"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="6.75" length="5.88" shape="448.85,267.41 447.94,266.19 446.82,265.31 445.51,264.79 444.00,264.61"/>
        <lane id=":B6_0_1" index="1" speed="8.31" length="9.24" shape="451.62,265.81 450.19,263.89 448.44,262.51 446.38,261.69 444.00,261.41"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" speed="9.62" length="12.60" shape="451.62,265.81 450.32,262.81 449.88,259.81 450.32,256.81 451.62,253.81"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="6.75" length="5.88" shape="457.16,257.01 456.55,258.41 456.35,259.81 456.55,261.21 457.16,262.61"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="10.78" length="15.96" shape="457.16,257.01 454.69,260.33 451.67,262.71 448.11,264.13 444.00,264.61"/>
        <lane id=":B6_4_1" index="1" speed="9.63" length="12.60" shape="454.39,255.41 452.44,258.03 450.06,259.91 447.24,261.03 444.00,261.41"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" speed="6.75" length="5.88" shape="444.00,255.01 445.51,254.83 446.82,254.31 447.94,253.43 448.85,252.21"/>
        <lane id=":B6_6_1" index="1" speed="8.31" length="9.24" shape="444.00,258.21 446.38,257.93 448.44,257.11 450.19,255.73 451.62,253.81"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="9.63" length="3.02" shape="444.00,258.21 447.00,258.56"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="9.63" length="9.58" shape="447.00,258.56 447.24,258.59 450.06,259.71 452.44,261.59 454.39,264.21"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="10.76" length="15.91" shape="607.70,351.21 605.16,351.88 602.46,353.88 599.62,357.21 596.61,361.87"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="22.78" shape="607.70,351.21 584.91,351.21"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="22.78" shape="607.70,348.01 584.91,348.01"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="12.74" length="3.61" shape="607.70,348.01 604.16,347.29"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="12.74" length="18.95" shape="604.16,347.29 603.42,347.14 599.23,344.54 595.11,340.21 591.07,334.15"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="10.76" length="15.91" shape="596.61,330.95 599.62,335.61 602.46,338.94 605.16,340.94 607.70,341.61"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="29.12" shape="593.84,332.55 596.84,339.48 597.85,346.41 596.84,353.34 593.84,360.27"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="8.80" length="8.98" shape="593.84,332.55 596.63,339.31 596.44,340.97"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="8.80" length="15.38" shape="596.44,340.97 596.08,344.14 592.17,347.04 584.91,348.01"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="5.67" length="9.24" shape="584.91,341.61 587.67,341.24 589.15,340.14 589.36,338.31 588.30,335.75"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="13.89" length="22.78" shape="584.91,341.61 607.70,341.61"/>
        <lane id=":C1_8_1" index="1" speed="13.89" length="22.78" shape="584.91,344.81 607.70,344.81"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="8.80" length="5.36" shape="584.91,344.81 590.23,345.52"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="8.80" length="19.01" shape="590.23,345.52 592.17,345.78 596.08,348.68 596.63,353.51 593.84,360.27"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="5.67" length="9.24" shape="588.30,357.07 589.36,354.51 589.15,352.68 587.67,351.58 584.91,351.21"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="12.70" length="22.40" shape="588.30,357.07 590.61,351.74 591.38,346.41 590.61,341.08 588.30,335.75"/>
        <lane id=":C1_12_1" index="1" speed="13.59" length="25.76" shape="591.07,358.67 593.73,352.54 594.61,346.41 593.73,340.28 591.07,334.15"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="12.74" length="3.89" shape="591.07,358.67 593.23,355.43"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="12.74" length="18.66" shape="593.23,355.43 595.11,352.61 599.23,348.28 603.42,345.68 607.70,344.81"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="10.76" length="15.91" shape="499.69,528.68 497.84,526.82 494.77,525.49 490.46,524.69 484.92,524.42"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="22.78" shape="499.69,528.68 488.30,508.95"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="22.78" shape="502.46,527.08 491.07,507.36"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="12.74" length="3.61" shape="502.46,527.08 501.31,523.66"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="12.74" length="18.95" shape="501.31,523.66 501.08,522.95 501.23,518.02 502.92,512.29 506.16,505.76"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="10.76" length="15.91" shape="511.70,508.96 509.16,513.89 507.70,518.02 507.31,521.35 508.00,523.88"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="29.12" shape="508.93,507.36 504.43,513.42 498.92,517.75 492.42,520.35 484.92,521.22"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="8.80" length="12.18" shape="508.93,507.36 504.46,513.15 500.00,515.09"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="8.80" length="12.18" shape="500.00,515.09 495.54,513.15 491.07,507.36"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="5.67" length="9.24" shape="496.61,504.16 498.31,506.35 500.00,507.09 501.69,506.35 503.39,504.16"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="13.89" length="22.78" shape="496.61,504.16 508.00,523.88"/>
        <lane id=":C2_8_1" index="1" speed="13.89" length="22.78" shape="493.84,505.76 505.23,525.48"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="8.81" length="5.36" shape="493.84,505.76 495.89,510.71"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="8.81" length="19.01" shape="495.89,510.71 496.63,512.52 496.08,517.35 492.17,520.25 484.92,521.22"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="5.67" length="9.24" shape="484.92,514.82 487.67,514.45 489.15,513.35 489.36,511.52 488.30,508.95"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="13.18" length="24.16" shape="484.92,514.82 492.25,514.25 498.23,512.55 502.87,509.72 506.16,505.76"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="12.74" length="3.89" shape="484.92,518.02 488.80,518.27"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="12.74" length="18.66" shape="488.80,518.27 492.19,518.49 498.00,519.89 502.35,522.22 505.23,525.48"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="10.76" length="15.91" shape="315.08,524.42 309.54,524.69 305.23,525.49 302.16,526.82 300.31,528.68"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="29.12" shape="315.08,521.22 307.58,520.35 301.08,517.75 295.57,513.42 291.07,507.36"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.81" length="8.98" shape="315.08,521.22 307.83,520.25 306.49,519.26"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="8.81" length="15.38" shape="306.49,519.26 303.92,517.35 303.37,512.52 306.16,505.76"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="5.67" length="9.24" shape="311.70,508.95 310.64,511.52 310.85,513.35 312.33,514.45 315.08,514.82"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.89" length="22.78" shape="311.70,508.95 300.31,528.68"/>
        <lane id=":C3_4_1" index="1" speed="13.89" length="22.78" shape="308.93,507.36 297.54,527.08"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="8.80" length="5.36" shape="308.93,507.36 305.66,511.60"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="8.80" length="19.01" shape="305.66,511.60 304.46,513.15 300.00,515.09 295.54,513.15 291.07,507.36"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="5.67" length="9.24" shape="296.61,504.16 298.31,506.35 300.00,507.09 301.69,506.35 303.39,504.16"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="12.70" length="22.40" shape="296.61,504.16 300.08,508.82 304.31,512.15 309.31,514.15 315.08,514.82"/>
        <lane id=":C3_8_1" index="1" speed="13.59" length="25.76" shape="293.84,505.76 297.83,511.12 302.69,514.95 308.45,517.25 315.08,518.02"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="12.74" length="3.89" shape="293.84,505.76 295.57,509.24"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="12.74" length="18.66" shape="295.57,509.24 297.08,512.29 298.77,518.02 298.92,522.95 297.54,527.08"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="10.76" length="15.91" shape="292.00,523.88 292.69,521.35 292.30,518.02 290.84,513.89 288.30,508.96"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="13.89" length="22.78" shape="292.00,523.88 303.39,504.16"/>
        <lane id=":C3_12_1" index="1" speed="13.89" length="22.78" shape="294.77,525.48 306.16,505.76"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="12.74" length="3.61" shape="294.77,525.48 297.16,522.78"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="12.74" length="18.95" shape="297.16,522.78 297.65,522.22 302.00,519.89 307.81,518.49 315.08,518.02"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="10.76" length="15.91" shape="203.39,361.87 200.38,357.21 197.54,353.88 194.84,351.88 192.30,351.21"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="29.12" shape="206.16,360.27 203.16,353.34 202.15,346.41 203.16,339.48 206.16,332.55"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.80" length="8.98" shape="206.16,360.27 203.37,353.51 203.56,351.85"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="8.80" length="15.38" shape="203.56,351.85 203.92,348.68 207.83,345.78 215.09,344.81"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="5.67" length="9.24" shape="215.09,351.21 212.33,351.58 210.85,352.68 210.64,354.51 211.70,357.07"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="22.78" shape="215.09,351.21 192.30,351.21"/>
        <lane id=":C4_4_1" index="1" speed="13.89" length="22.78" shape="215.09,348.01 192.30,348.01"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="8.80" length="5.36" shape="215.09,348.01 209.77,347.30"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="8.80" length="19.01" shape="209.77,347.30 207.83,347.04 203.92,344.14 203.37,339.31 206.16,332.55"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="5.67" length="9.24" shape="211.70,335.75 210.64,338.31 210.85,340.14 212.33,341.24 215.09,341.61"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="12.70" length="22.40" shape="211.70,335.75 209.39,341.08 208.62,346.41 209.39,351.74 211.70,357.07"/>
        <lane id=":C4_8_1" index="1" speed="13.59" length="25.76" shape="208.93,334.15 206.27,340.28 205.39,346.41 206.27,352.54 208.93,358.67"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="12.74" length="3.89" shape="208.93,334.15 206.77,337.39"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="12.74" length="18.66" shape="206.77,337.39 204.89,340.21 200.77,344.54 196.58,347.14 192.30,348.01"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="10.76" length="15.91" shape="192.30,341.61 194.84,340.94 197.54,338.94 200.38,335.61 203.39,330.95"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="13.89" length="22.78" shape="192.30,341.61 215.09,341.61"/>
        <lane id=":C4_12_1" index="1" speed="13.89" length="22.78" shape="192.30,344.81 215.09,344.81"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="12.74" length="3.61" shape="192.30,344.81 195.84,345.53"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="12.74" length="18.95" shape="195.84,345.53 196.58,345.68 200.77,348.28 204.89,352.61 208.93,358.67"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.67" length="9.24" shape="303.39,188.67 301.69,186.48 300.00,185.74 298.31,186.47 296.61,188.67"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.89" length="22.78" shape="303.39,188.67 292.00,168.95"/>
        <lane id=":C5_1_1" index="1" speed="13.89" length="22.78" shape="306.16,187.07 294.77,167.35"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="8.80" length="5.36" shape="306.16,187.07 304.11,182.12"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="8.80" length="19.01" shape="304.11,182.12 303.37,180.31 303.92,175.48 307.83,172.58 315.09,171.61"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="5.67" length="9.24" shape="315.09,178.01 312.33,178.38 310.85,179.48 310.64,181.31 311.70,183.87"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="12.70" length="22.40" shape="315.09,178.01 309.31,178.68 304.31,180.68 300.08,184.01 296.61,188.67"/>
        <lane id=":C5_5_1" index="1" speed="13.59" length="25.76" shape="315.09,174.81 308.45,175.58 302.69,177.88 297.83,181.71 293.84,187.07"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="12.74" length="3.89" shape="315.09,174.81 311.20,174.56"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="12.74" length="18.66" shape="311.20,174.56 307.81,174.34 302.00,172.94 297.65,170.61 294.77,167.35"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="10.76" length="15.91" shape="300.31,164.15 302.16,166.01 305.23,167.34 309.54,168.14 315.09,168.41"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="13.89" length="22.78" shape="300.31,164.15 311.70,183.87"/>
        <lane id=":C5_9_1" index="1" speed="13.89" length="22.78" shape="297.54,165.75 308.93,185.47"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="12.74" length="3.61" shape="297.54,165.75 298.69,169.17"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="12.74" length="18.95" shape="298.69,169.17 298.92,169.88 298.77,174.81 297.08,180.54 293.84,187.07"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="10.76" length="15.91" shape="288.30,183.87 290.84,178.94 292.30,174.81 292.69,171.48 292.00,168.95"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="13.89" length="29.12" shape="291.07,185.47 295.57,179.41 301.08,175.08 307.58,172.48 315.09,171.61"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" speed="8.80" length="8.98" shape="291.07,185.47 295.54,179.67 297.06,179.01"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" speed="8.80" length="15.38" shape="297.06,179.01 300.00,177.74 304.46,179.68 308.93,185.47"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="5.67" length="9.24" shape="503.39,188.67 501.69,186.47 500.00,185.74 498.31,186.48 496.61,188.67"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="12.70" length="22.40" shape="503.39,188.67 499.92,184.01 495.69,180.68 490.69,178.68 484.91,178.01"/>
        <lane id=":C6_1_1" index="1" speed="13.59" length="25.76" shape="506.16,187.07 502.17,181.71 497.31,177.88 491.55,175.58 484.91,174.81"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="12.74" length="3.89" shape="506.16,187.07 504.43,183.58"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" speed="12.74" length="18.66" shape="504.43,183.58 502.92,180.54 501.23,174.81 501.08,169.88 502.46,165.75"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="10.76" length="15.91" shape="508.00,168.95 507.31,171.48 507.70,174.81 509.16,178.94 511.70,183.87"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="13.89" length="22.78" shape="508.00,168.95 496.61,188.67"/>
        <lane id=":C6_5_1" index="1" speed="13.89" length="22.78" shape="505.23,167.35 493.84,187.07"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="12.74" length="3.61" shape="505.23,167.35 502.84,170.05"/>
    </edge>
    <edge id=":C6_17" function="internal">
        <lane id=":C6_17_0" index="0" speed="12.74" length="18.95" shape="502.84,170.05 502.35,170.61 498.00,172.94 492.19,174.34 484.91,174.81"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="10.76" length="15.91" shape="484.91,168.41 490.46,168.14 494.77,167.34 497.84,166.01 499.69,164.15"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="13.89" length="32.48" shape="484.91,168.41 493.28,169.38 500.54,172.28 506.68,177.11 511.70,183.87"/>
        <lane id=":C6_9_1" index="1" speed="13.89" length="29.12" shape="484.91,171.61 492.42,172.48 498.92,175.08 504.43,179.41 508.93,185.47"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="8.80" length="8.98" shape="484.91,171.61 492.17,172.58 493.51,173.57"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" speed="8.80" length="15.38" shape="493.51,173.57 496.08,175.48 496.63,180.31 493.84,187.07"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="5.67" length="9.24" shape="488.30,183.87 489.36,181.31 489.15,179.48 487.67,178.38 484.91,178.01"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="13.89" length="22.78" shape="488.30,183.87 499.69,164.15"/>
        <lane id=":C6_13_1" index="1" speed="13.89" length="22.78" shape="491.07,185.47 502.46,165.75"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" speed="8.80" length="5.36" shape="491.07,185.47 494.34,181.23"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" speed="8.80" length="19.01" shape="494.34,181.23 495.54,179.68 500.00,177.74 504.46,179.67 508.93,185.47"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="10.76" length="15.91" shape="707.70,351.21 705.16,351.88 702.46,353.88 699.62,357.21 696.61,361.87"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="22.78" shape="707.70,351.21 684.91,351.21"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="22.78" shape="707.70,348.01 684.91,348.01"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="12.74" length="3.61" shape="707.70,348.01 704.16,347.29"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="12.74" length="18.95" shape="704.16,347.29 703.42,347.14 699.23,344.54 695.11,340.21 691.07,334.15"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="10.76" length="15.91" shape="696.61,330.95 699.62,335.61 702.46,338.94 705.16,340.94 707.70,341.61"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="29.12" shape="693.84,332.55 696.84,339.48 697.85,346.41 696.84,353.34 693.84,360.27"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="8.80" length="8.98" shape="693.84,332.55 696.63,339.31 696.44,340.97"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="8.80" length="15.38" shape="696.44,340.97 696.08,344.14 692.17,347.04 684.91,348.01"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="5.67" length="9.24" shape="684.91,341.61 687.67,341.24 689.15,340.14 689.36,338.31 688.30,335.75"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="13.89" length="22.78" shape="684.91,341.61 707.70,341.61"/>
        <lane id=":D1_8_1" index="1" speed="13.89" length="22.78" shape="684.91,344.81 707.70,344.81"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="8.80" length="5.36" shape="684.91,344.81 690.23,345.52"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="8.80" length="19.01" shape="690.23,345.52 692.17,345.78 696.08,348.68 696.63,353.51 693.84,360.27"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="5.67" length="9.24" shape="688.30,357.07 689.36,354.51 689.15,352.68 687.67,351.58 684.91,351.21"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="12.70" length="22.40" shape="688.30,357.07 690.61,351.74 691.38,346.41 690.61,341.08 688.30,335.75"/>
        <lane id=":D1_12_1" index="1" speed="13.59" length="25.76" shape="691.07,358.67 693.73,352.54 694.61,346.41 693.73,340.28 691.07,334.15"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="12.74" length="3.89" shape="691.07,358.67 693.23,355.43"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="12.74" length="18.66" shape="693.23,355.43 695.11,352.61 699.23,348.28 703.42,345.68 707.70,344.81"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="10.76" length="15.91" shape="549.69,615.28 547.84,613.42 544.77,612.09 540.46,611.29 534.91,611.02"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="22.78" shape="549.69,615.28 538.30,595.56"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="22.78" shape="552.46,613.68 541.07,593.96"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="12.74" length="3.61" shape="552.46,613.68 551.31,610.26"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="12.74" length="18.95" shape="551.31,610.26 551.08,609.55 551.23,604.62 552.92,598.89 556.16,592.36"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="10.76" length="15.91" shape="561.70,595.56 559.16,600.49 557.70,604.62 557.31,607.95 558.00,610.48"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="29.12" shape="558.93,593.96 554.43,600.02 548.92,604.35 542.42,606.95 534.91,607.82"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="8.80" length="8.98" shape="558.93,593.96 554.46,599.75 552.94,600.42"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="8.80" length="15.38" shape="552.94,600.42 550.00,601.69 545.54,599.75 541.07,593.96"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="5.67" length="9.24" shape="546.61,590.76 548.31,592.95 550.00,593.69 551.69,592.96 553.39,590.76"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="13.89" length="22.78" shape="546.61,590.76 558.00,610.48"/>
        <lane id=":D2_8_1" index="1" speed="13.89" length="22.78" shape="543.84,592.36 555.23,612.08"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="8.80" length="5.36" shape="543.84,592.36 545.89,597.31"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="8.80" length="19.01" shape="545.89,597.31 546.63,599.12 546.08,603.95 542.17,606.85 534.91,607.82"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="5.67" length="9.24" shape="534.91,601.42 537.67,601.05 539.15,599.95 539.36,598.12 538.30,595.56"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="12.70" length="22.40" shape="534.91,601.42 540.69,600.75 545.69,598.75 549.92,595.42 553.39,590.76"/>
        <lane id=":D2_12_1" index="1" speed="13.59" length="25.76" shape="534.91,604.62 541.55,603.85 547.31,601.55 552.17,597.72 556.16,592.36"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="12.74" length="3.89" shape="534.91,604.62 538.80,604.87"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="12.74" length="18.66" shape="538.80,604.87 542.19,605.09 548.00,606.49 552.35,608.82 555.23,612.08"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="10.76" length="15.91" shape="265.09,611.02 259.54,611.29 255.23,612.09 252.16,613.42 250.31,615.28"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="29.12" shape="265.09,607.82 257.58,606.95 251.08,604.35 245.57,600.02 241.07,593.96"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.80" length="8.98" shape="265.09,607.82 257.83,606.85 256.49,605.86"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="8.80" length="15.38" shape="256.49,605.86 253.92,603.95 253.37,599.12 256.16,592.36"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="5.67" length="9.24" shape="261.70,595.56 260.64,598.12 260.85,599.95 262.33,601.05 265.09,601.42"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="13.89" length="22.78" shape="261.70,595.56 250.31,615.28"/>
        <lane id=":D3_4_1" index="1" speed="13.89" length="22.78" shape="258.93,593.96 247.54,613.68"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="8.80" length="5.36" shape="258.93,593.96 255.66,598.20"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="8.80" length="19.01" shape="255.66,598.20 254.46,599.75 250.00,601.69 245.54,599.75 241.07,593.96"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="5.67" length="9.24" shape="246.61,590.76 248.31,592.96 250.00,593.69 251.69,592.95 253.39,590.76"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="12.70" length="22.40" shape="246.61,590.76 250.08,595.42 254.31,598.75 259.31,600.75 265.09,601.42"/>
        <lane id=":D3_8_1" index="1" speed="13.59" length="25.76" shape="243.84,592.36 247.83,597.72 252.69,601.55 258.45,603.85 265.09,604.62"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="12.74" length="3.89" shape="243.84,592.36 245.57,595.85"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="12.74" length="18.66" shape="245.57,595.85 247.08,598.89 248.77,604.62 248.92,609.55 247.54,613.68"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="10.76" length="15.91" shape="242.00,610.48 242.69,607.95 242.30,604.62 240.84,600.49 238.30,595.56"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="13.89" length="22.78" shape="242.00,610.48 253.39,590.76"/>
        <lane id=":D3_12_1" index="1" speed="13.89" length="22.78" shape="244.77,612.08 256.16,592.36"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="12.74" length="3.61" shape="244.77,612.08 247.16,609.38"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="12.74" length="18.95" shape="247.16,609.38 247.65,608.82 252.00,606.49 257.81,605.09 265.09,604.62"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="10.76" length="15.91" shape="103.39,361.87 100.38,357.21 97.54,353.88 94.84,351.88 92.30,351.21"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="29.12" shape="106.16,360.27 103.16,353.34 102.15,346.41 103.16,339.48 106.16,332.55"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.80" length="8.98" shape="106.16,360.27 103.37,353.51 103.56,351.85"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="8.80" length="15.38" shape="103.56,351.85 103.92,348.68 107.83,345.78 115.09,344.81"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="5.67" length="9.24" shape="115.09,351.21 112.33,351.58 110.85,352.68 110.64,354.51 111.70,357.07"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="13.89" length="22.78" shape="115.09,351.21 92.30,351.21"/>
        <lane id=":D4_4_1" index="1" speed="13.89" length="22.78" shape="115.09,348.01 92.30,348.01"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="8.80" length="5.36" shape="115.09,348.01 109.77,347.30"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="8.80" length="19.01" shape="109.77,347.30 107.83,347.04 103.92,344.14 103.37,339.31 106.16,332.55"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="5.67" length="9.24" shape="111.70,335.75 110.64,338.31 110.85,340.14 112.33,341.24 115.09,341.61"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="12.70" length="22.40" shape="111.70,335.75 109.39,341.08 108.62,346.41 109.39,351.74 111.70,357.07"/>
        <lane id=":D4_8_1" index="1" speed="13.59" length="25.76" shape="108.93,334.15 106.27,340.28 105.39,346.41 106.27,352.54 108.93,358.67"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="12.74" length="3.89" shape="108.93,334.15 106.77,337.39"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" speed="12.74" length="18.66" shape="106.77,337.39 104.89,340.21 100.77,344.54 96.58,347.14 92.30,348.01"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="10.76" length="15.91" shape="92.30,341.61 94.84,340.94 97.54,338.94 100.38,335.61 103.39,330.95"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="13.89" length="22.78" shape="92.30,341.61 115.09,341.61"/>
        <lane id=":D4_12_1" index="1" speed="13.89" length="22.78" shape="92.30,344.81 115.09,344.81"/>
    </edge>
    <edge id=":D4_14" function="internal">
        <lane id=":D4_14_0" index="0" speed="12.74" length="3.61" shape="92.30,344.81 95.84,345.53"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" speed="12.74" length="18.95" shape="95.84,345.53 96.58,345.68 100.77,348.28 104.89,352.61 108.93,358.67"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="5.67" length="9.24" shape="253.39,102.06 251.69,99.87 250.00,99.13 248.31,99.87 246.61,102.06"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.89" length="22.78" shape="253.39,102.06 242.00,82.34"/>
        <lane id=":D5_1_1" index="1" speed="13.89" length="22.78" shape="256.16,100.46 244.77,80.74"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="8.81" length="5.36" shape="256.16,100.46 254.11,95.51"/>
    </edge>
    <edge id=":D5_15" function="internal">
        <lane id=":D5_15_0" index="0" speed="8.81" length="19.01" shape="254.11,95.51 253.37,93.70 253.92,88.87 257.83,85.97 265.08,85.00"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="5.67" length="9.24" shape="265.08,91.40 262.33,91.77 260.85,92.87 260.64,94.70 261.70,97.26"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="12.70" length="22.40" shape="265.08,91.40 259.31,92.07 254.31,94.07 250.08,97.40 246.61,102.06"/>
        <lane id=":D5_5_1" index="1" speed="13.59" length="25.76" shape="265.08,88.20 258.45,88.97 252.69,91.27 247.83,95.10 243.84,100.46"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" speed="12.74" length="3.89" shape="265.08,88.20 261.20,87.95"/>
    </edge>
    <edge id=":D5_16" function="internal">
        <lane id=":D5_16_0" index="0" speed="12.74" length="18.66" shape="261.20,87.95 257.81,87.73 252.00,86.33 247.65,84.00 244.77,80.74"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="10.76" length="15.91" shape="250.31,77.54 252.16,79.40 255.23,80.73 259.54,81.53 265.08,81.80"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="13.89" length="22.78" shape="250.31,77.54 261.70,97.26"/>
        <lane id=":D5_9_1" index="1" speed="13.89" length="22.78" shape="247.54,79.14 258.93,98.86"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="12.74" length="3.61" shape="247.54,79.14 248.69,82.56"/>
    </edge>
    <edge id=":D5_17" function="internal">
        <lane id=":D5_17_0" index="0" speed="12.74" length="18.95" shape="248.69,82.56 248.92,83.27 248.77,88.20 247.08,93.93 243.84,100.46"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" speed="10.76" length="15.91" shape="238.30,97.26 240.84,92.33 242.30,88.20 242.69,84.87 242.00,82.34"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="13.89" length="29.12" shape="241.07,98.86 245.57,92.80 251.08,88.47 257.58,85.87 265.08,85.00"/>
    </edge>
    <edge id=":D5_14" function="internal">
        <lane id=":D5_14_0" index="0" speed="8.80" length="8.98" shape="241.07,98.86 245.54,93.07 247.06,92.40"/>
    </edge>
    <edge id=":D5_18" function="internal">
        <lane id=":D5_18_0" index="0" speed="8.80" length="15.38" shape="247.06,92.40 250.00,91.13 254.46,93.07 258.93,98.86"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="5.67" length="9.24" shape="553.39,102.06 551.69,99.87 550.00,99.13 548.31,99.87 546.61,102.06"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="12.70" length="22.40" shape="553.39,102.06 549.92,97.40 545.69,94.07 540.69,92.07 534.92,91.40"/>
        <lane id=":D6_1_1" index="1" speed="13.59" length="25.76" shape="556.16,100.46 552.17,95.10 547.31,91.27 541.55,88.97 534.92,88.20"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="12.74" length="3.89" shape="556.16,100.46 554.43,96.97"/>
    </edge>
    <edge id=":D6_15" function="internal">
        <lane id=":D6_15_0" index="0" speed="12.74" length="18.66" shape="554.43,96.97 552.92,93.93 551.23,88.20 551.08,83.27 552.46,79.14"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="10.76" length="15.91" shape="558.00,82.34 557.31,84.87 557.70,88.20 559.16,92.33 561.70,97.26"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="13.89" length="22.78" shape="558.00,82.34 546.61,102.06"/>
        <lane id=":D6_5_1" index="1" speed="13.89" length="22.78" shape="555.23,80.74 543.84,100.46"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" speed="12.74" length="3.61" shape="555.23,80.74 552.84,83.44"/>
    </edge>
    <edge id=":D6_16" function="internal">
        <lane id=":D6_16_0" index="0" speed="12.74" length="18.95" shape="552.84,83.44 552.35,84.00 548.00,86.33 542.19,87.73 534.92,88.20"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="10.76" length="15.91" shape="534.92,81.80 540.46,81.53 544.77,80.73 547.84,79.40 549.69,77.54"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="13.89" length="29.12" shape="534.92,85.00 542.42,85.87 548.92,88.47 554.43,92.80 558.93,98.86"/>
    </edge>
    <edge id=":D6_10" function="internal">
        <lane id=":D6_10_0" index="0" speed="8.81" length="8.98" shape="534.92,85.00 542.17,85.97 543.51,86.96"/>
    </edge>
    <edge id=":D6_17" function="internal">
        <lane id=":D6_17_0" index="0" speed="8.81" length="15.38" shape="543.51,86.96 546.08,88.87 546.63,93.70 543.84,100.46"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="5.67" length="9.24" shape="538.30,97.26 539.36,94.70 539.15,92.87 537.67,91.77 534.92,91.40"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" speed="13.89" length="22.78" shape="538.30,97.26 549.69,77.54"/>
        <lane id=":D6_12_1" index="1" speed="13.89" length="22.78" shape="541.07,98.86 552.46,79.14"/>
    </edge>
    <edge id=":D6_14" function="internal">
        <lane id=":D6_14_0" index="0" speed="8.80" length="5.36" shape="541.07,98.86 544.34,94.62"/>
    </edge>
    <edge id=":D6_18" function="internal">
        <lane id=":D6_18_0" index="0" speed="8.80" length="19.01" shape="544.34,94.62 545.54,93.07 550.00,91.13 554.46,93.07 558.93,98.86"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="13.89" length="32.48" shape="796.61,330.95 799.96,338.68 801.08,346.41 799.96,354.14 796.61,361.87"/>
        <lane id=":E1_0_1" index="1" speed="13.89" length="29.12" shape="793.84,332.55 796.84,339.48 797.85,346.41 796.84,353.34 793.84,360.27"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="8.80" length="8.98" shape="793.84,332.55 796.63,339.31 796.44,340.97"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="8.80" length="15.38" shape="796.44,340.97 796.08,344.14 792.17,347.04 784.91,348.01"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="5.67" length="9.24" shape="784.91,341.61 787.67,341.24 789.15,340.14 789.36,338.31 788.30,335.75"/>
        <lane id=":E1_3_1" index="1" speed="7.40" length="16.80" shape="784.91,344.81 789.92,344.14 792.61,342.14 793.00,338.81 791.07,334.15"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="8.80" length="24.37" shape="784.91,344.81 792.17,345.78 796.08,348.68 796.63,353.51 793.84,360.27"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="5.67" length="9.24" shape="788.30,357.07 789.36,354.51 789.15,352.68 787.67,351.58 784.91,351.21"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="12.70" length="22.40" shape="788.30,357.07 790.61,351.74 791.38,346.41 790.61,341.08 788.30,335.75"/>
        <lane id=":E1_7_1" index="1" speed="13.59" length="25.76" shape="791.07,358.67 793.73,352.54 794.61,346.41 793.73,340.28 791.07,334.15"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="13.89" length="32.48" shape="611.70,682.16 606.68,688.92 600.54,693.75 593.28,696.65 584.91,697.62"/>
        <lane id=":E2_0_1" index="1" speed="13.89" length="29.12" shape="608.93,680.56 604.43,686.62 598.92,690.95 592.42,693.55 584.91,694.42"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="8.80" length="8.98" shape="608.93,680.56 604.46,686.36 602.94,687.02"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="8.80" length="15.38" shape="602.94,687.02 600.00,688.29 595.54,686.35 591.07,680.56"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="5.67" length="9.24" shape="596.61,677.36 598.31,679.55 600.00,680.29 601.69,679.56 603.39,677.36"/>
        <lane id=":E2_3_1" index="1" speed="7.40" length="16.80" shape="593.84,678.96 596.92,682.95 600.00,684.29 603.08,682.96 606.16,678.96"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="8.80" length="24.37" shape="593.84,678.96 596.63,685.72 596.08,690.55 592.17,693.45 584.91,694.42"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="5.67" length="9.24" shape="584.91,688.02 587.67,687.65 589.15,686.55 589.36,684.72 588.30,682.16"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="12.70" length="22.40" shape="584.91,688.02 590.69,687.35 595.69,685.35 599.92,682.02 603.39,677.36"/>
        <lane id=":E2_7_1" index="1" speed="13.59" length="25.76" shape="584.91,691.22 591.55,690.45 597.31,688.15 602.17,684.32 606.16,678.96"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="13.89" length="32.48" shape="215.09,697.62 206.72,696.65 199.46,693.75 193.32,688.92 188.30,682.16"/>
        <lane id=":E3_0_1" index="1" speed="13.89" length="29.12" shape="215.09,694.42 207.58,693.55 201.08,690.95 195.57,686.62 191.07,680.56"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" speed="8.80" length="8.98" shape="215.09,694.42 207.83,693.45 206.49,692.46"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="8.80" length="15.38" shape="206.49,692.46 203.92,690.55 203.37,685.72 206.16,678.96"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="5.67" length="9.24" shape="211.70,682.16 210.64,684.72 210.85,686.55 212.33,687.65 215.09,688.02"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="8.80" length="24.37" shape="208.93,680.56 204.46,686.35 200.00,688.29 195.54,686.36 191.07,680.56"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="5.67" length="9.24" shape="196.61,677.36 198.31,679.56 200.00,680.29 201.69,679.55 203.39,677.36"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="12.70" length="22.40" shape="196.61,677.36 200.08,682.02 204.31,685.35 209.31,687.35 215.09,688.02"/>
        <lane id=":E3_6_1" index="1" speed="13.59" length="25.76" shape="193.84,678.96 197.83,684.32 202.69,688.15 208.45,690.45 215.09,691.22"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="13.89" length="32.48" shape="3.39,361.87 0.04,354.14 -1.08,346.41 0.04,338.68 3.39,330.95"/>
        <lane id=":E4_0_1" index="1" speed="13.89" length="29.12" shape="6.16,360.27 3.16,353.34 2.15,346.41 3.16,339.48 6.16,332.55"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="8.80" length="8.98" shape="6.16,360.27 3.37,353.51 3.56,351.85"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="8.80" length="15.38" shape="3.56,351.85 3.92,348.68 7.83,345.78 15.09,344.81"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="5.67" length="9.24" shape="15.09,351.21 12.33,351.58 10.85,352.68 10.64,354.51 11.70,357.07"/>
        <lane id=":E4_3_1" index="1" speed="7.40" length="16.80" shape="15.09,348.01 10.08,348.68 7.39,350.68 7.00,354.01 8.93,358.67"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="8.80" length="24.37" shape="15.09,348.01 7.83,347.04 3.92,344.14 3.37,339.31 6.16,332.55"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="5.67" length="9.24" shape="11.70,335.75 10.64,338.31 10.85,340.14 12.33,341.24 15.09,341.61"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="12.70" length="22.40" shape="11.70,335.75 9.39,341.08 8.62,346.41 9.39,351.74 11.70,357.07"/>
        <lane id=":E4_7_1" index="1" speed="13.59" length="25.76" shape="8.93,334.15 6.27,340.28 5.39,346.41 6.27,352.54 8.93,358.67"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="5.67" length="9.24" shape="203.39,15.46 201.69,13.27 200.00,12.53 198.31,13.26 196.61,15.46"/>
        <lane id=":E5_0_1" index="1" speed="7.40" length="16.80" shape="206.16,13.86 203.08,9.87 200.00,8.53 196.92,9.86 193.84,13.86"/>
    </edge>
    <edge id=":E5_2" function="internal">
        <lane id=":E5_2_0" index="0" speed="8.80" length="24.37" shape="206.16,13.86 203.37,7.10 203.92,2.27 207.83,-0.63 215.09,-1.60"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="5.67" length="9.24" shape="215.09,4.80 212.33,5.17 210.85,6.27 210.64,8.10 211.70,10.66"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="12.70" length="22.40" shape="215.09,4.80 209.31,5.47 204.31,7.47 200.08,10.80 196.61,15.46"/>
        <lane id=":E5_4_1" index="1" speed="13.59" length="25.76" shape="215.09,1.60 208.45,2.37 202.69,4.67 197.83,8.50 193.84,13.86"/>
    </edge>
    <edge id=":E5_6" function="internal">
        <lane id=":E5_6_0" index="0" speed="13.89" length="32.48" shape="188.30,10.66 193.32,3.90 199.46,-0.93 206.72,-3.83 215.09,-4.80"/>
        <lane id=":E5_6_1" index="1" speed="13.89" length="29.12" shape="191.07,12.26 195.57,6.20 201.08,1.87 207.58,-0.73 215.09,-1.60"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="8.80" length="8.98" shape="191.07,12.26 195.54,6.46 197.06,5.80"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" speed="8.80" length="15.38" shape="197.06,5.80 200.00,4.53 204.46,6.47 208.93,12.26"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="5.67" length="9.24" shape="603.39,15.46 601.69,13.26 600.00,12.53 598.31,13.27 596.61,15.46"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="12.70" length="22.40" shape="603.39,15.46 599.92,10.80 595.69,7.47 590.69,5.47 584.91,4.80"/>
        <lane id=":E6_1_1" index="1" speed="13.59" length="25.76" shape="606.16,13.86 602.17,8.50 597.31,4.67 591.55,2.37 584.91,1.60"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="13.89" length="32.48" shape="584.91,-4.80 593.28,-3.83 600.54,-0.93 606.68,3.90 611.70,10.66"/>
        <lane id=":E6_3_1" index="1" speed="13.89" length="29.12" shape="584.91,-1.60 592.42,-0.73 598.92,1.87 604.43,6.20 608.93,12.26"/>
    </edge>
    <edge id=":E6_5" function="internal">
        <lane id=":E6_5_0" index="0" speed="8.80" length="8.98" shape="584.91,-1.60 592.17,-0.63 593.51,0.36"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="8.80" length="15.38" shape="593.51,0.36 596.08,2.27 596.63,7.10 593.84,13.86"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" speed="5.67" length="9.24" shape="588.30,10.66 589.36,8.10 589.15,6.27 587.67,5.17 584.91,4.80"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" speed="8.80" length="24.37" shape="591.07,12.26 595.54,6.47 600.00,4.53 604.46,6.46 608.93,12.26"/>
    </edge>

    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="87.99" shape="501.15,354.01 457.16,430.21"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="87.99" shape="498.38,352.41 454.39,428.61"/>
    </edge>
    <edge id="B1B6" from="B1" to="B6" priority="-1">
        <lane id="B1B6_0" index="0" speed="13.89" length="87.99" shape="492.84,343.61 448.85,267.41"/>
        <lane id="B1B6_1" index="1" speed="13.89" length="87.99" shape="495.61,342.01 451.62,265.81"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="78.91" shape="506.00,341.61 584.91,341.61"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="78.91" shape="506.00,344.81 584.91,344.81"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="87.99" shape="448.85,425.41 492.84,349.21"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="87.99" shape="451.62,427.01 495.61,350.81"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="87.99" shape="444.00,437.81 356.00,437.81"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="87.99" shape="444.00,434.61 356.00,434.61"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="78.92" shape="457.16,435.81 496.61,504.16"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="78.92" shape="454.39,437.41 493.84,505.76"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="87.99" shape="356.00,428.21 444.00,428.21"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="87.99" shape="356.00,431.41 444.00,431.41"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="87.99" shape="342.84,430.21 298.85,354.01"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="87.99" shape="345.61,428.61 301.62,352.41"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="78.92" shape="351.15,440.61 311.70,508.95"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="78.92" shape="348.38,439.01 308.93,507.36"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="87.99" shape="307.16,349.21 351.15,425.41"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="87.99" shape="304.39,350.81 348.38,427.01"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="87.99" shape="298.85,338.81 342.84,262.61"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="87.99" shape="301.62,340.41 345.61,264.21"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="78.91" shape="294.00,351.21 215.09,351.21"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="78.91" shape="294.00,348.01 215.09,348.01"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="87.99" shape="351.15,267.41 307.16,343.61"/>
        <lane id="B5B4_1" index="1" speed="13.89" length="87.99" shape="348.38,265.81 304.39,342.01"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="87.99" shape="356.00,255.01 444.00,255.01"/>
        <lane id="B5B6_1" index="1" speed="13.89" length="87.99" shape="356.00,258.21 444.00,258.21"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="78.91" shape="342.84,257.01 303.39,188.67"/>
        <lane id="B5C5_1" index="1" speed="13.89" length="78.91" shape="345.61,255.41 306.16,187.07"/>
    </edge>
    <edge id="B6B1" from="B6" to="B1" priority="-1">
        <lane id="B6B1_0" index="0" speed="13.89" length="87.99" shape="457.16,262.61 501.15,338.81"/>
        <lane id="B6B1_1" index="1" speed="13.89" length="87.99" shape="454.39,264.21 498.38,340.41"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="87.99" shape="444.00,264.61 356.00,264.61"/>
        <lane id="B6B5_1" index="1" speed="13.89" length="87.99" shape="444.00,261.41 356.00,261.41"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="78.91" shape="448.85,252.21 488.30,183.87"/>
        <lane id="B6C6_1" index="1" speed="13.89" length="78.91" shape="451.62,253.81 491.07,185.47"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="78.91" shape="584.91,351.21 506.00,351.21"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="78.91" shape="584.91,348.01 506.00,348.01"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="169.83" shape="596.61,361.87 511.70,508.96"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="169.83" shape="593.84,360.27 508.93,507.36"/>
    </edge>
    <edge id="C1C6" from="C1" to="C6" priority="-1">
        <lane id="C1C6_0" index="0" speed="13.89" length="169.83" shape="588.30,335.75 503.39,188.67"/>
        <lane id="C1C6_1" index="1" speed="13.89" length="169.83" shape="591.07,334.15 506.16,187.07"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="77.22" shape="607.70,341.61 684.91,341.61"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="77.22" shape="607.70,344.81 684.91,344.81"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="78.92" shape="488.30,508.95 448.85,440.61"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="78.92" shape="491.07,507.36 451.62,439.01"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="169.83" shape="503.39,504.16 588.30,357.07"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="169.83" shape="506.16,505.76 591.07,358.67"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="169.83" shape="484.92,524.42 315.08,524.42"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="169.83" shape="484.92,521.22 315.08,521.22"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="77.22" shape="508.00,523.88 546.61,590.76"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="77.22" shape="505.23,525.48 543.84,592.36"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="78.92" shape="303.39,504.16 342.84,435.81"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="78.92" shape="306.16,505.76 345.61,437.41"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="169.83" shape="315.08,514.82 484.92,514.82"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="169.83" shape="315.08,518.02 484.92,518.02"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="169.83" shape="288.30,508.96 203.39,361.87"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="169.83" shape="291.07,507.36 206.16,360.27"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="77.22" shape="300.31,528.68 261.70,595.56"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="77.22" shape="297.54,527.08 258.93,593.96"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="78.91" shape="215.09,341.61 294.00,341.61"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="78.91" shape="215.09,344.81 294.00,344.81"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="169.83" shape="211.70,357.07 296.61,504.16"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="169.83" shape="208.93,358.67 293.84,505.76"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="169.83" shape="203.39,330.95 288.30,183.87"/>
        <lane id="C4C5_1" index="1" speed="13.89" length="169.83" shape="206.16,332.55 291.07,185.47"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="77.22" shape="192.30,351.21 115.09,351.21"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="77.22" shape="192.30,348.01 115.09,348.01"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="78.91" shape="311.70,183.87 351.15,252.21"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="78.91" shape="308.93,185.47 348.38,253.81"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="169.83" shape="296.61,188.67 211.70,335.75"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="169.83" shape="293.84,187.07 208.93,334.15"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="169.83" shape="315.09,168.41 484.91,168.41"/>
        <lane id="C5C6_1" index="1" speed="13.89" length="169.83" shape="315.09,171.61 484.91,171.61"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="77.23" shape="292.00,168.95 253.39,102.06"/>
        <lane id="C5D5_1" index="1" speed="13.89" length="77.23" shape="294.77,167.35 256.16,100.46"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="78.91" shape="496.61,188.67 457.16,257.01"/>
        <lane id="C6B6_1" index="1" speed="13.89" length="78.91" shape="493.84,187.07 454.39,255.41"/>
    </edge>
    <edge id="C6C1" from="C6" to="C1" priority="-1">
        <lane id="C6C1_0" index="0" speed="13.89" length="169.83" shape="511.70,183.87 596.61,330.95"/>
        <lane id="C6C1_1" index="1" speed="13.89" length="169.83" shape="508.93,185.47 593.84,332.55"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="169.83" shape="484.91,178.01 315.09,178.01"/>
        <lane id="C6C5_1" index="1" speed="13.89" length="169.83" shape="484.91,174.81 315.09,174.81"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="77.23" shape="499.69,164.15 538.30,97.26"/>
        <lane id="C6D6_1" index="1" speed="13.89" length="77.23" shape="502.46,165.75 541.07,98.86"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="77.22" shape="684.91,351.21 607.70,351.21"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="77.22" shape="684.91,348.01 607.70,348.01"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="269.83" shape="696.61,361.87 561.70,595.56"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="269.83" shape="693.84,360.27 558.93,593.96"/>
    </edge>
    <edge id="D1D6" from="D1" to="D6" priority="-1">
        <lane id="D1D6_0" index="0" speed="13.89" length="269.83" shape="688.30,335.75 553.39,102.06"/>
        <lane id="D1D6_1" index="1" speed="13.89" length="269.83" shape="691.07,334.15 556.16,100.46"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="77.22" shape="707.70,341.61 784.91,341.61"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="77.22" shape="707.70,344.81 784.91,344.81"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="77.22" shape="538.30,595.56 499.69,528.68"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="77.22" shape="541.07,593.96 502.46,527.08"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="269.83" shape="553.39,590.76 688.30,357.07"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="269.83" shape="556.16,592.36 691.07,358.67"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="269.83" shape="534.91,611.02 265.09,611.02"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="269.83" shape="534.91,607.82 265.09,607.82"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="77.22" shape="558.00,610.48 596.61,677.36"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="77.22" shape="555.23,612.08 593.84,678.96"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="77.22" shape="253.39,590.76 292.00,523.88"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="77.22" shape="256.16,592.36 294.77,525.48"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="269.83" shape="265.09,601.42 534.91,601.42"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="269.83" shape="265.09,604.62 534.91,604.62"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="269.83" shape="238.30,595.56 103.39,361.87"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="269.83" shape="241.07,593.96 106.16,360.27"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="77.22" shape="250.31,615.28 211.70,682.16"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="77.22" shape="247.54,613.68 208.93,680.56"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="77.22" shape="115.09,341.61 192.30,341.61"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="77.22" shape="115.09,344.81 192.30,344.81"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="269.83" shape="111.70,357.07 246.61,590.76"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="269.83" shape="108.93,358.67 243.84,592.36"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="269.83" shape="103.39,330.95 238.30,97.26"/>
        <lane id="D4D5_1" index="1" speed="13.89" length="269.83" shape="106.16,332.55 241.07,98.86"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="77.22" shape="92.30,351.21 15.09,351.21"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="77.22" shape="92.30,348.01 15.09,348.01"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="77.23" shape="261.70,97.26 300.31,164.15"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="77.23" shape="258.93,98.86 297.54,165.75"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="269.83" shape="246.61,102.06 111.70,335.75"/>
        <lane id="D5D4_1" index="1" speed="13.89" length="269.83" shape="243.84,100.46 108.93,334.15"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="269.83" shape="265.08,81.80 534.92,81.80"/>
        <lane id="D5D6_1" index="1" speed="13.89" length="269.83" shape="265.08,85.00 534.92,85.00"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="13.89" length="77.22" shape="242.00,82.34 203.39,15.46"/>
        <lane id="D5E5_1" index="1" speed="13.89" length="77.22" shape="244.77,80.74 206.16,13.86"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="13.89" length="77.23" shape="546.61,102.06 508.00,168.95"/>
        <lane id="D6C6_1" index="1" speed="13.89" length="77.23" shape="543.84,100.46 505.23,167.35"/>
    </edge>
    <edge id="D6D1" from="D6" to="D1" priority="-1">
        <lane id="D6D1_0" index="0" speed="13.89" length="269.83" shape="561.70,97.26 696.61,330.95"/>
        <lane id="D6D1_1" index="1" speed="13.89" length="269.83" shape="558.93,98.86 693.84,332.55"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="13.89" length="269.83" shape="534.92,91.40 265.08,91.40"/>
        <lane id="D6D5_1" index="1" speed="13.89" length="269.83" shape="534.92,88.20 265.08,88.20"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="13.89" length="77.22" shape="549.69,77.54 588.30,10.66"/>
        <lane id="D6E6_1" index="1" speed="13.89" length="77.22" shape="552.46,79.14 591.07,12.26"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="77.22" shape="784.91,351.21 707.70,351.21"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="77.22" shape="784.91,348.01 707.70,348.01"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="369.83" shape="796.61,361.87 611.70,682.16"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="369.83" shape="793.84,360.27 608.93,680.56"/>
    </edge>
    <edge id="E1E6" from="E1" to="E6" priority="-1">
        <lane id="E1E6_0" index="0" speed="13.89" length="369.83" shape="788.30,335.75 603.39,15.46"/>
        <lane id="E1E6_1" index="1" speed="13.89" length="369.83" shape="791.07,334.15 606.16,13.86"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="77.22" shape="588.30,682.16 549.69,615.28"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="77.22" shape="591.07,680.56 552.46,613.68"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="369.83" shape="603.39,677.36 788.30,357.07"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="369.83" shape="606.16,678.96 791.07,358.67"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="369.83" shape="584.91,697.62 215.09,697.62"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="369.83" shape="584.91,694.42 215.09,694.42"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="77.22" shape="203.39,677.36 242.00,610.48"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="77.22" shape="206.16,678.96 244.77,612.08"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="369.83" shape="215.09,688.02 584.91,688.02"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="369.83" shape="215.09,691.22 584.91,691.22"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="369.83" shape="188.30,682.16 3.39,361.87"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="369.83" shape="191.07,680.56 6.16,360.27"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="77.22" shape="15.09,341.61 92.30,341.61"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="77.22" shape="15.09,344.81 92.30,344.81"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="369.83" shape="11.70,357.07 196.61,677.36"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="369.83" shape="8.93,358.67 193.84,678.96"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="369.83" shape="3.39,330.95 188.30,10.66"/>
        <lane id="E4E5_1" index="1" speed="13.89" length="369.83" shape="6.16,332.55 191.07,12.26"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="77.22" shape="211.70,10.66 250.31,77.54"/>
        <lane id="E5D5_1" index="1" speed="13.89" length="77.22" shape="208.93,12.26 247.54,79.14"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="369.83" shape="196.61,15.46 11.70,335.75"/>
        <lane id="E5E4_1" index="1" speed="13.89" length="369.83" shape="193.84,13.86 8.93,334.15"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="13.89" length="369.83" shape="215.09,-4.80 584.91,-4.80"/>
        <lane id="E5E6_1" index="1" speed="13.89" length="369.83" shape="215.09,-1.60 584.91,-1.60"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" speed="13.89" length="77.22" shape="596.61,15.46 558.00,82.34"/>
        <lane id="E6D6_1" index="1" speed="13.89" length="77.22" shape="593.84,13.86 555.23,80.74"/>
    </edge>
    <edge id="E6E1" from="E6" to="E1" priority="-1">
        <lane id="E6E1_0" index="0" speed="13.89" length="369.83" shape="611.70,10.66 796.61,330.95"/>
        <lane id="E6E1_1" index="1" speed="13.89" length="369.83" shape="608.93,12.26 793.84,332.55"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="13.89" length="369.83" shape="584.91,4.80 215.09,4.80"/>
        <lane id="E6E5_1" index="1" speed="13.89" length="369.83" shape="584.91,1.60 215.09,1.60"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgGrr"/>
        <phase duration="3"  state="GGyyyyGrr"/>
        <phase duration="42" state="GGrrrrGGG"/>
        <phase duration="3"  state="GGrrrrGyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="Gyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GrrGGGGGg"/>
        <phase duration="3"  state="GrrGGyyyy"/>
        <phase duration="42" state="GGGGGrrrr"/>
        <phase duration="3"  state="GyyGGrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgGrrGGG"/>
        <phase duration="3"  state="yyyGrrGGy"/>
        <phase duration="42" state="rrrGGGGGr"/>
        <phase duration="3"  state="rrrGyyGGr"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgGrr"/>
        <phase duration="3"  state="GGyyyyGrr"/>
        <phase duration="42" state="GGrrrrGGG"/>
        <phase duration="3"  state="GGrrrrGyy"/>
    </tlLogic>
    <tlLogic id="B6" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrrGyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="37" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryygrrrryyg"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG"/>
        <phase duration="3"  state="rrrrrryrrrrrry"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="C6" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyy"/>
    </tlLogic>
    <tlLogic id="D6" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="E5" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrrGyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="E6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrr"/>
        <phase duration="3"  state="Gyyyyyrr"/>
        <phase duration="42" state="GrrrrrGG"/>
        <phase duration="3"  state="Grrrrryy"/>
    </tlLogic>

    <junction id="B1" type="traffic_light" x="500.00" y="346.41" incLanes="C1B1_0 C1B1_1 B6B1_0 B6B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_2_0 :B1_3_0 :B1_3_1 :B1_9_0 :B1_6_0 :B1_7_0 :B1_7_1" shape="506.00,352.81 506.00,340.01 504.59,339.79 503.98,339.51 503.44,339.12 502.96,338.62 502.54,338.01 491.46,344.41 491.97,345.74 492.03,346.41 491.97,347.08 491.78,347.74 491.46,348.41 502.54,354.81 503.44,353.70 503.98,353.31 504.59,353.03 505.27,352.87">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="000000000" foes="110100000" cont="0"/>
        <request index="3" response="000000000" foes="110000000" cont="0"/>
        <request index="4" response="000000000" foes="110000000" cont="0"/>
        <request index="5" response="000000111" foes="110000111" cont="1"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000111100" foes="000111100" cont="0"/>
        <request index="8" response="000111100" foes="000111100" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="450.00" y="433.01" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_3_0 :B2_3_1 :B2_9_0 :B2_6_0 :B2_6_1 :B2_8_0" shape="447.46,441.41 458.54,435.01 458.03,433.68 457.97,433.01 458.03,432.34 458.22,431.68 458.54,431.01 447.46,424.61 446.56,425.72 446.02,426.11 445.41,426.39 444.73,426.55 444.00,426.61 444.00,439.41 445.41,439.63 446.02,439.91 446.56,440.30 447.04,440.80">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="350.00" y="433.01" incLanes="B2B3_0 B2B3_1 B4B3_0 B4B3_1 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_3_0 :B3_3_1 :B3_5_0 :B3_6_0 :B3_6_1 :B3_9_0" shape="356.00,439.41 356.00,426.61 354.59,426.39 353.98,426.11 353.44,425.72 352.96,425.22 352.54,424.61 341.46,431.01 341.97,432.34 342.03,433.01 341.97,433.68 341.78,434.34 341.46,435.01 352.54,441.41 353.44,440.30 353.98,439.91 354.59,439.63 355.27,439.47">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="111100000" foes="111100000" cont="0"/>
        <request index="2" response="111100000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000000" foes="100000110" cont="0"/>
        <request index="6" response="000000000" foes="000000110" cont="0"/>
        <request index="7" response="000000000" foes="000000110" cont="0"/>
        <request index="8" response="000111000" foes="000111110" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="300.00" y="346.41" incLanes="B3B4_0 B3B4_1 B5B4_0 B5B4_1 C4B4_0 C4B4_1" intLanes=":B4_0_0 :B4_0_1 :B4_9_0 :B4_3_0 :B4_4_0 :B4_4_1 :B4_6_0 :B4_6_1 :B4_8_0" shape="297.46,354.81 308.54,348.41 308.03,347.08 307.97,346.41 308.03,345.74 308.22,345.08 308.54,344.41 297.46,338.01 296.56,339.12 296.02,339.51 295.41,339.79 294.73,339.95 294.00,340.01 294.00,352.81 295.41,353.03 296.02,353.31 296.56,353.70 297.04,354.20">
        <request index="0" response="000000000" foes="000110000" cont="0"/>
        <request index="1" response="000000000" foes="000110000" cont="0"/>
        <request index="2" response="111000000" foes="111110000" cont="1"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="100000111" foes="100000111" cont="0"/>
        <request index="5" response="100000111" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000000000" foes="000110100" cont="0"/>
    </junction>
    <junction id="B5" type="traffic_light" x="350.00" y="259.81" incLanes="B6B5_0 B6B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1" intLanes=":B5_0_0 :B5_0_1 :B5_2_0 :B5_3_0 :B5_3_1 :B5_9_0 :B5_6_0 :B5_7_0 :B5_7_1" shape="356.00,266.21 356.00,253.41 354.59,253.19 353.98,252.91 353.44,252.52 352.96,252.02 352.54,251.41 341.46,257.81 341.97,259.14 342.03,259.81 341.97,260.48 341.78,261.14 341.46,261.81 352.54,268.21 353.44,267.10 353.98,266.71 354.59,266.43 355.27,266.27">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="000000000" foes="110100000" cont="0"/>
        <request index="3" response="000000000" foes="110000000" cont="0"/>
        <request index="4" response="000000000" foes="110000000" cont="0"/>
        <request index="5" response="000000111" foes="110000111" cont="1"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000111100" foes="000111100" cont="0"/>
        <request index="8" response="000111100" foes="000111100" cont="0"/>
    </junction>
    <junction id="B6" type="traffic_light" x="450.00" y="259.81" incLanes="B1B6_0 B1B6_1 C6B6_0 C6B6_1 B5B6_0 B5B6_1" intLanes=":B6_0_0 :B6_0_1 :B6_2_0 :B6_3_0 :B6_4_0 :B6_4_1 :B6_6_0 :B6_6_1 :B6_9_0" shape="447.46,268.21 458.54,261.81 458.03,260.48 457.97,259.81 458.03,259.14 458.22,258.48 458.54,257.81 447.46,251.41 446.56,252.52 446.02,252.91 445.41,253.19 444.73,253.35 444.00,253.41 444.00,266.21 445.41,266.43 446.02,266.71 446.56,267.10 447.04,267.60">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="600.00" y="346.41" incLanes="D1C1_0 D1C1_1 C6C1_0 C6C1_1 B1C1_0 B1C1_1 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_15_0 :C1_4_0 :C1_5_0 :C1_16_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_17_0 :C1_11_0 :C1_12_0 :C1_12_1 :C1_18_0" shape="607.70,352.81 607.70,340.01 604.84,338.91 603.27,337.54 601.61,335.63 599.85,333.16 598.00,330.15 586.91,336.55 587.58,338.47 587.41,339.14 586.91,339.63 586.08,339.91 584.91,340.01 584.91,352.81 586.91,353.19 587.41,353.68 587.58,354.35 587.42,355.22 586.92,356.27 598.00,362.67 599.85,359.66 601.61,357.19 603.27,355.28 604.84,353.91 606.31,353.08">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="100000000000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="100001101000000" foes="111001101100000" cont="1"/>
        <request index="4"  response="000001100000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000011100001110" foes="100011100001110" cont="0"/>
        <request index="6"  response="011011100001110" foes="011011100001110" cont="1"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="000000001000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="10" response="100000001000110" foes="111000001100110" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100101110" foes="000011100101110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="500.00" y="519.62" incLanes="D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_14_0 :C2_4_0 :C2_5_0 :C2_15_0 :C2_7_0 :C2_8_0 :C2_8_1 :C2_16_0 :C2_11_0 :C2_12_0 :C2_17_0" shape="498.31,529.48 509.39,523.08 508.91,520.06 509.31,518.02 510.14,515.62 511.40,512.87 513.09,509.76 502.00,503.36 500.67,504.89 500.00,505.09 499.33,504.89 498.67,504.32 498.00,503.36 486.91,509.75 487.58,511.68 487.42,512.35 486.92,512.83 486.08,513.12 484.92,513.22 484.92,526.02 488.45,526.12 491.47,526.40 493.96,526.89 495.93,527.56 497.38,528.43">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001101000000" foes="11001101100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001110" foes="10011100001110" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000110" foes="11000001100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011101001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="300.00" y="519.62" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 C4C3_0 C4C3_1 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_15_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_16_0 :C3_7_0 :C3_8_0 :C3_8_1 :C3_17_0 :C3_11_0 :C3_12_0 :C3_12_1 :C3_18_0" shape="315.08,526.02 315.08,513.22 313.08,512.83 312.58,512.35 312.42,511.68 312.58,510.81 313.09,509.75 302.00,503.36 300.67,504.89 300.00,505.09 299.33,504.89 298.67,504.32 298.00,503.36 286.91,509.76 288.60,512.87 289.86,515.62 290.69,518.02 291.09,520.06 291.06,521.75 290.61,523.08 301.69,529.48 304.07,527.56 306.04,526.89 308.53,526.40 311.55,526.12">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111000001110000" foes="111010001110000" cont="0"/>
        <request index="2"  response="111001101110000" foes="111001101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="000000000000100" foes="100011100000111" cont="0"/>
        <request index="5"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="6"  response="011010000000100" foes="011011100000110" cont="1"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="12" response="000010000000000" foes="000011111000110" cont="0"/>
        <request index="13" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="14" response="000010000110100" foes="000011100110110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="200.00" y="346.41" incLanes="C3C4_0 C3C4_1 B4C4_0 B4C4_1 C5C4_0 C5C4_1 D4C4_0 D4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_15_0 :C4_3_0 :C4_4_0 :C4_4_1 :C4_16_0 :C4_7_0 :C4_8_0 :C4_8_1 :C4_17_0 :C4_11_0 :C4_12_0 :C4_12_1 :C4_18_0" shape="202.00,362.67 213.08,356.27 212.42,354.35 212.59,353.68 213.09,353.19 213.92,352.91 215.09,352.81 215.09,340.01 213.09,339.63 212.59,339.14 212.42,338.47 212.59,337.60 213.09,336.55 202.00,330.15 200.15,333.16 198.39,335.63 196.73,337.54 195.16,338.91 193.69,339.74 192.30,340.01 192.30,352.81 195.16,353.91 196.73,355.28 198.39,357.19 200.15,359.66">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111000001110000" foes="111010001110000" cont="0"/>
        <request index="2"  response="111001101110000" foes="111001101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="000000000000100" foes="100011100000111" cont="0"/>
        <request index="5"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="6"  response="011010000000100" foes="011011100000110" cont="1"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="12" response="000010000000000" foes="000011111000110" cont="0"/>
        <request index="13" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="14" response="000010000110100" foes="000011100110110" cont="1"/>
    </junction>
    <junction id="C5" type="traffic_light" x="300.00" y="173.21" incLanes="B5C5_0 B5C5_1 C6C5_0 C6C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_15_0 :C5_4_0 :C5_5_0 :C5_5_1 :C5_16_0 :C5_8_0 :C5_9_0 :C5_9_1 :C5_17_0 :C5_12_0 :C5_13_0 :C5_18_0" shape="302.00,189.47 313.09,183.07 312.42,181.15 312.59,180.48 313.09,179.99 313.92,179.71 315.09,179.61 315.09,166.81 311.55,166.71 308.54,166.43 306.04,165.94 304.07,165.27 302.62,164.40 301.70,163.35 290.61,169.75 291.09,172.77 290.69,174.81 289.86,177.21 288.60,179.96 286.91,183.07 298.00,189.47 299.33,187.93 300.00,187.74 300.67,187.93 301.33,188.51">
        <request index="0"  response="000000000000000" foes="000000001100000" cont="0"/>
        <request index="1"  response="100000000000000" foes="111100011100000" cont="0"/>
        <request index="2"  response="100000010000000" foes="111100011100000" cont="0"/>
        <request index="3"  response="100011010000000" foes="110011011100000" cont="1"/>
        <request index="4"  response="000011000000000" foes="000011000000000" cont="0"/>
        <request index="5"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="6"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="7"  response="010111000001110" foes="010111000001110" cont="1"/>
        <request index="8"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="9"  response="000000010000000" foes="110000011111000" cont="0"/>
        <request index="10" response="100000010000000" foes="110000011111000" cont="0"/>
        <request index="11" response="100000010000110" foes="110000011100110" cont="1"/>
        <request index="12" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="13" response="000111000001110" foes="000111010001110" cont="0"/>
        <request index="14" response="000111001101110" foes="000111001101110" cont="1"/>
    </junction>
    <junction id="C6" type="traffic_light" x="500.00" y="173.21" incLanes="C1C6_0 C1C6_1 D6C6_0 D6C6_1 C5C6_0 C5C6_1 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_16_0 :C6_4_0 :C6_5_0 :C6_5_1 :C6_17_0 :C6_8_0 :C6_9_0 :C6_9_1 :C6_18_0 :C6_12_0 :C6_13_0 :C6_13_1 :C6_19_0" shape="502.00,189.47 513.09,183.07 511.40,179.96 510.14,177.21 509.31,174.81 508.91,172.77 508.94,171.08 509.39,169.75 498.30,163.35 495.93,165.27 493.96,165.94 491.46,166.43 488.45,166.71 484.91,166.81 484.91,179.61 486.91,179.99 487.41,180.48 487.58,181.15 487.41,182.02 486.91,183.07 498.00,189.47 499.33,187.93 500.00,187.74 500.67,187.93 501.33,188.51">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="700.00" y="346.41" incLanes="E1D1_0 E1D1_1 D6D1_0 D6D1_1 C1D1_0 C1D1_1 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_15_0 :D1_4_0 :D1_5_0 :D1_16_0 :D1_7_0 :D1_8_0 :D1_8_1 :D1_17_0 :D1_11_0 :D1_12_0 :D1_12_1 :D1_18_0" shape="707.70,352.81 707.70,340.01 704.84,338.91 703.27,337.54 701.61,335.63 699.85,333.16 698.00,330.15 686.91,336.55 687.58,338.47 687.41,339.14 686.91,339.63 686.08,339.91 684.91,340.01 684.91,352.81 686.91,353.19 687.41,353.68 687.58,354.35 687.41,355.22 686.91,356.27 698.00,362.67 699.85,359.66 701.61,357.19 703.27,355.28 704.84,353.91 706.31,353.08">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="100000000000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="100001101000000" foes="111001101100000" cont="1"/>
        <request index="4"  response="000001100000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000011100001110" foes="100011100001110" cont="0"/>
        <request index="6"  response="011011100001110" foes="011011100001110" cont="1"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="000000001000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="10" response="100000001000110" foes="111000001100110" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100101110" foes="000011100101110" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="550.00" y="606.22" incLanes="E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_15_0 :D2_4_0 :D2_5_0 :D2_16_0 :D2_7_0 :D2_8_0 :D2_8_1 :D2_17_0 :D2_11_0 :D2_12_0 :D2_12_1 :D2_18_0" shape="548.31,616.08 559.39,609.68 558.91,606.66 559.31,604.62 560.14,602.22 561.40,599.47 563.09,596.36 552.00,589.96 550.67,591.50 550.00,591.69 549.33,591.50 548.67,590.92 548.00,589.96 536.91,596.36 537.58,598.28 537.41,598.95 536.91,599.44 536.08,599.72 534.91,599.82 534.91,612.62 538.45,612.72 541.46,613.00 543.96,613.49 545.93,614.16 547.38,615.03">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="100000000000000" foes="111110001100000" cont="0"/>
        <request index="2"  response="100000001000000" foes="111110001100000" cont="0"/>
        <request index="3"  response="100001101000000" foes="111001101100000" cont="1"/>
        <request index="4"  response="000001100000000" foes="000001100000000" cont="0"/>
        <request index="5"  response="000011100001110" foes="100011100001110" cont="0"/>
        <request index="6"  response="011011100001110" foes="011011100001110" cont="1"/>
        <request index="7"  response="000000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="000000001000000" foes="111000001111000" cont="0"/>
        <request index="9"  response="100000001000000" foes="111000001111000" cont="0"/>
        <request index="10" response="100000001000110" foes="111000001100110" cont="1"/>
        <request index="11" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="12" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="13" response="000011110001110" foes="000011111001110" cont="0"/>
        <request index="14" response="000011100101110" foes="000011100101110" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="250.00" y="606.22" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 D4D3_0 D4D3_1 E3D3_0 E3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_15_0 :D3_3_0 :D3_4_0 :D3_4_1 :D3_16_0 :D3_7_0 :D3_8_0 :D3_8_1 :D3_17_0 :D3_11_0 :D3_12_0 :D3_12_1 :D3_18_0" shape="265.09,612.62 265.09,599.82 263.09,599.44 262.59,598.95 262.42,598.28 262.59,597.41 263.09,596.36 252.00,589.96 250.67,591.50 250.00,591.69 249.33,591.50 248.67,590.92 248.00,589.96 236.91,596.36 238.60,599.47 239.86,602.22 240.69,604.62 241.09,606.66 241.06,608.35 240.61,609.68 251.69,616.08 254.07,614.16 256.04,613.49 258.54,613.00 261.55,612.72">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111000001110000" foes="111010001110000" cont="0"/>
        <request index="2"  response="111001101110000" foes="111001101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="000000000000100" foes="100011100000111" cont="0"/>
        <request index="5"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="6"  response="011010000000100" foes="011011100000110" cont="1"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="12" response="000010000000000" foes="000011111000110" cont="0"/>
        <request index="13" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="14" response="000010000110100" foes="000011100110110" cont="1"/>
    </junction>
    <junction id="D4" type="traffic_light" x="100.00" y="346.41" incLanes="D3D4_0 D3D4_1 C4D4_0 C4D4_1 D5D4_0 D5D4_1 E4D4_0 E4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_15_0 :D4_3_0 :D4_4_0 :D4_4_1 :D4_16_0 :D4_7_0 :D4_8_0 :D4_8_1 :D4_17_0 :D4_11_0 :D4_12_0 :D4_12_1 :D4_18_0" shape="102.00,362.67 113.09,356.27 112.42,354.35 112.59,353.68 113.09,353.19 113.92,352.91 115.09,352.81 115.09,340.01 113.09,339.63 112.59,339.14 112.42,338.47 112.59,337.60 113.09,336.55 102.00,330.15 100.15,333.16 98.39,335.63 96.73,337.54 95.16,338.91 93.69,339.74 92.30,340.01 92.30,352.81 95.16,353.91 96.73,355.28 98.39,357.19 100.15,359.66">
        <request index="0"  response="000000000110000" foes="000000000110000" cont="0"/>
        <request index="1"  response="111000001110000" foes="111010001110000" cont="0"/>
        <request index="2"  response="111001101110000" foes="111001101110000" cont="1"/>
        <request index="3"  response="000000000000000" foes="000001100000000" cont="0"/>
        <request index="4"  response="000000000000100" foes="100011100000111" cont="0"/>
        <request index="5"  response="000010000000100" foes="100011100000111" cont="0"/>
        <request index="6"  response="011010000000100" foes="011011100000110" cont="1"/>
        <request index="7"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="8"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="9"  response="111000001111000" foes="111000001111100" cont="0"/>
        <request index="10" response="111000001110010" foes="111000001110010" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="12" response="000010000000000" foes="000011111000110" cont="0"/>
        <request index="13" response="000010000000100" foes="000011111000110" cont="0"/>
        <request index="14" response="000010000110100" foes="000011100110110" cont="1"/>
    </junction>
    <junction id="D5" type="traffic_light" x="250.00" y="86.60" incLanes="C5D5_0 C5D5_1 D6D5_0 D6D5_1 E5D5_0 E5D5_1 D4D5_0 D4D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_15_0 :D5_4_0 :D5_5_0 :D5_5_1 :D5_16_0 :D5_8_0 :D5_9_0 :D5_9_1 :D5_17_0 :D5_12_0 :D5_13_0 :D5_18_0" shape="252.00,102.86 263.09,96.47 262.42,94.54 262.58,93.87 263.08,93.39 263.92,93.10 265.08,93.00 265.08,80.20 261.55,80.10 258.53,79.82 256.04,79.33 254.07,78.66 252.62,77.79 251.69,76.74 240.61,83.14 241.09,86.16 240.69,88.20 239.86,90.60 238.60,93.35 236.91,96.46 248.00,102.86 249.33,101.32 250.00,101.13 250.67,101.32 251.33,101.90">
        <request index="0"  response="000000000000000" foes="000000001100000" cont="0"/>
        <request index="1"  response="100000000000000" foes="111100011100000" cont="0"/>
        <request index="2"  response="100000010000000" foes="111100011100000" cont="0"/>
        <request index="3"  response="100011010000000" foes="110011011100000" cont="1"/>
        <request index="4"  response="000011000000000" foes="000011000000000" cont="0"/>
        <request index="5"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="6"  response="000111000001111" foes="100111000001111" cont="0"/>
        <request index="7"  response="010111000001110" foes="010111000001110" cont="1"/>
        <request index="8"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="9"  response="000000010000000" foes="110000011111000" cont="0"/>
        <request index="10" response="100000010000000" foes="110000011111000" cont="0"/>
        <request index="11" response="100000010000110" foes="110000011100110" cont="1"/>
        <request index="12" response="000000000000110" foes="000000000000110" cont="0"/>
        <request index="13" response="000111000001110" foes="000111010001110" cont="0"/>
        <request index="14" response="000111001101110" foes="000111001101110" cont="1"/>
    </junction>
    <junction id="D6" type="traffic_light" x="550.00" y="86.60" incLanes="D1D6_0 D1D6_1 E6D6_0 E6D6_1 D5D6_0 D5D6_1 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_15_0 :D6_4_0 :D6_5_0 :D6_5_1 :D6_16_0 :D6_8_0 :D6_9_0 :D6_17_0 :D6_11_0 :D6_12_0 :D6_12_1 :D6_18_0" shape="552.00,102.86 563.09,96.46 561.40,93.35 560.14,90.60 559.31,88.20 558.91,86.16 558.94,84.47 559.39,83.14 548.31,76.74 545.93,78.66 543.96,79.33 541.47,79.82 538.45,80.10 534.92,80.20 534.92,93.00 536.92,93.39 537.42,93.87 537.58,94.54 537.42,95.41 536.91,96.47 548.00,102.86 549.33,101.32 550.00,101.13 550.67,101.32 551.33,101.90">
        <request index="0"  response="000000001100000" foes="000000001100000" cont="0"/>
        <request index="1"  response="111100011100000" foes="111110011100000" cont="0"/>
        <request index="2"  response="111100011100000" foes="111110011100000" cont="0"/>
        <request index="3"  response="111001011100000" foes="111001011100000" cont="1"/>
        <request index="4"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="5"  response="000000000001000" foes="100011000001111" cont="0"/>
        <request index="6"  response="000010000001000" foes="100011000001111" cont="0"/>
        <request index="7"  response="011010000001000" foes="011011000001110" cont="1"/>
        <request index="8"  response="011000000000000" foes="011000000000000" cont="0"/>
        <request index="9"  response="111000011100000" foes="111000011101000" cont="0"/>
        <request index="10" response="111000011100110" foes="111000011100110" cont="1"/>
        <request index="11" response="000000000000000" foes="000000000000110" cont="0"/>
        <request index="12" response="000010000000000" foes="000011110001110" cont="0"/>
        <request index="13" response="000010000001000" foes="000011110001110" cont="0"/>
        <request index="14" response="000010001101000" foes="000011001101110" cont="1"/>
    </junction>
    <junction id="E1" type="traffic_light" x="800.00" y="346.41" incLanes="E6E1_0 E6E1_1 D1E1_0 D1E1_1 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_0_1 :E1_9_0 :E1_3_0 :E1_3_1 :E1_5_0 :E1_6_0 :E1_7_0 :E1_7_1" shape="798.00,330.15 786.91,336.55 787.58,338.47 787.41,339.14 786.91,339.63 786.08,339.91 784.91,340.01 784.91,352.81 786.91,353.19 787.41,353.68 787.58,354.35 787.41,355.22 786.91,356.27 798.00,362.67 800.61,357.25 802.17,351.83 802.70,346.41 802.17,340.99 800.61,335.57">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="E2" type="traffic_light" x="600.00" y="692.82" incLanes="E1E2_0 E1E2_1 D2E2_0 D2E2_1 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_0_1 :E2_9_0 :E2_3_0 :E2_3_1 :E2_5_0 :E2_6_0 :E2_7_0 :E2_7_1" shape="613.09,682.96 602.00,676.56 600.67,678.10 600.00,678.29 599.33,678.10 598.67,677.52 598.00,676.56 586.91,682.96 587.58,684.88 587.41,685.55 586.91,686.04 586.08,686.32 584.91,686.42 584.91,699.22 590.91,698.77 596.39,697.41 601.35,695.15 605.78,691.99 609.69,687.93">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="E3" type="traffic_light" x="200.00" y="692.82" incLanes="E2E3_0 E2E3_1 D3E3_0 D3E3_1 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_0_1 :E3_8_0 :E3_3_0 :E3_4_0 :E3_5_0 :E3_6_0 :E3_6_1" shape="215.09,699.22 215.09,686.42 213.09,686.04 212.59,685.55 212.42,684.88 212.59,684.01 213.09,682.96 202.00,676.56 200.67,678.10 200.00,678.29 199.33,678.10 198.67,677.52 198.00,676.56 186.91,682.96 190.31,687.93 194.22,691.99 198.65,695.15 203.61,697.41 209.09,698.77">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="E4" type="traffic_light" x="0.00" y="346.41" incLanes="E3E4_0 E3E4_1 D4E4_0 D4E4_1 E5E4_0 E5E4_1" intLanes=":E4_0_0 :E4_0_1 :E4_9_0 :E4_3_0 :E4_3_1 :E4_5_0 :E4_6_0 :E4_7_0 :E4_7_1" shape="2.00,362.67 13.09,356.27 12.42,354.35 12.59,353.68 13.09,353.19 13.92,352.91 15.09,352.81 15.09,340.01 13.09,339.63 12.59,339.14 12.42,338.47 12.59,337.60 13.09,336.55 2.00,330.15 -0.61,335.57 -2.17,340.99 -2.70,346.41 -2.17,351.83 -0.61,357.25">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="E5" type="traffic_light" x="200.00" y="0.00" incLanes="D5E5_0 D5E5_1 E6E5_0 E6E5_1 E4E5_0 E4E5_1" intLanes=":E5_0_0 :E5_0_1 :E5_2_0 :E5_3_0 :E5_4_0 :E5_4_1 :E5_6_0 :E5_6_1 :E5_9_0" shape="202.00,16.26 213.09,9.86 212.42,7.94 212.59,7.27 213.09,6.78 213.92,6.50 215.09,6.40 215.09,-6.40 209.09,-5.95 203.61,-4.59 198.65,-2.33 194.22,0.83 190.31,4.89 186.91,9.86 198.00,16.26 199.33,14.72 200.00,14.53 200.67,14.72 201.33,15.30">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="E6" type="traffic_light" x="600.00" y="0.00" incLanes="E1E6_0 E1E6_1 E5E6_0 E5E6_1 D6E6_0 D6E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_1_1 :E6_3_0 :E6_3_1 :E6_8_0 :E6_6_0 :E6_7_0" shape="602.00,16.26 613.09,9.86 609.69,4.89 605.78,0.83 601.35,-2.33 596.39,-4.59 590.91,-5.95 584.91,-6.40 584.91,6.40 586.91,6.78 587.41,7.27 587.58,7.94 587.41,8.81 586.91,9.86 598.00,16.26 599.33,14.72 600.00,14.53 600.67,14.72 601.33,15.30">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>

    <junction id=":B1_9_0" type="internal" x="499.58" y="343.18" incLanes=":B1_5_0 C1B1_0 C1B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_2_0 :B1_7_0 :B1_7_1"/>
    <junction id=":B2_9_0" type="internal" x="452.59" y="431.04" incLanes=":B2_5_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_8_0"/>
    <junction id=":B3_9_0" type="internal" x="347.41" y="434.98" incLanes=":B3_8_0 B4B3_0 B4B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_3_1 :B3_5_0"/>
    <junction id=":B4_9_0" type="internal" x="300.42" y="349.64" incLanes=":B4_2_0 C4B4_0 C4B4_1" intLanes=":B4_4_0 :B4_4_1 :B4_6_0 :B4_6_1 :B4_8_0"/>
    <junction id=":B5_9_0" type="internal" x="349.58" y="256.58" incLanes=":B5_5_0 B6B5_0 B6B5_1" intLanes=":B5_0_0 :B5_0_1 :B5_2_0 :B5_7_0 :B5_7_1"/>
    <junction id=":B6_9_0" type="internal" x="447.00" y="258.56" incLanes=":B6_8_0 C6B6_0 C6B6_1" intLanes=":B6_2_0 :B6_4_0 :B6_4_1"/>
    <junction id=":C1_15_0" type="internal" x="604.16" y="347.29" incLanes=":C1_3_0 B1C1_0 B1C1_1" intLanes=":C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_12_0 :C1_12_1 :C1_14_0"/>
    <junction id=":C1_16_0" type="internal" x="596.44" y="340.97" incLanes=":C1_6_0 C2C1_0 C2C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_8_0 :C1_8_1 :C1_10_0 :C1_11_0 :C1_12_0 :C1_12_1"/>
    <junction id=":C1_17_0" type="internal" x="590.23" y="345.52" incLanes=":C1_10_0 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_6_0 :C1_12_0 :C1_12_1 :C1_14_0"/>
    <junction id=":C1_18_0" type="internal" x="593.23" y="355.43" incLanes=":C1_14_0 C6C1_0 C6C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_8_0 :C1_8_1 :C1_10_0"/>
    <junction id=":C2_14_0" type="internal" x="501.31" y="523.66" incLanes=":C2_3_0 B2C2_0 B2C2_1" intLanes=":C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_8_1 :C2_12_0 :C2_13_0"/>
    <junction id=":C2_15_0" type="internal" x="500.00" y="515.09" incLanes=":C2_6_0 C3C2_0" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_8_0 :C2_8_1 :C2_10_0 :C2_11_0 :C2_12_0"/>
    <junction id=":C2_16_0" type="internal" x="495.89" y="510.71" incLanes=":C2_10_0 D2C2_0 D2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_6_0 :C2_12_0 :C2_13_0"/>
    <junction id=":C2_17_0" type="internal" x="488.80" y="518.27" incLanes=":C2_13_0 C1C2_0 C1C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_8_0 :C2_8_1 :C2_10_0"/>
    <junction id=":C3_15_0" type="internal" x="306.49" y="519.26" incLanes=":C3_2_0 C4C3_0 C4C3_1" intLanes=":C3_4_0 :C3_4_1 :C3_6_0 :C3_7_0 :C3_8_0 :C3_8_1 :C3_12_0 :C3_12_1 :C3_14_0"/>
    <junction id=":C3_16_0" type="internal" x="305.66" y="511.60" incLanes=":C3_6_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_8_0 :C3_8_1 :C3_10_0 :C3_11_0 :C3_12_0 :C3_12_1"/>
    <junction id=":C3_17_0" type="internal" x="295.57" y="509.24" incLanes=":C3_10_0 C2C3_0 C2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_4_1 :C3_6_0 :C3_12_0 :C3_12_1 :C3_14_0"/>
    <junction id=":C3_18_0" type="internal" x="297.16" y="522.78" incLanes=":C3_14_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_8_0 :C3_8_1 :C3_10_0"/>
    <junction id=":C4_15_0" type="internal" x="203.56" y="351.85" incLanes=":C4_2_0 C5C4_0 C5C4_1" intLanes=":C4_4_0 :C4_4_1 :C4_6_0 :C4_7_0 :C4_8_0 :C4_8_1 :C4_12_0 :C4_12_1 :C4_14_0"/>
    <junction id=":C4_16_0" type="internal" x="209.77" y="347.30" incLanes=":C4_6_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_8_0 :C4_8_1 :C4_10_0 :C4_11_0 :C4_12_0 :C4_12_1"/>
    <junction id=":C4_17_0" type="internal" x="206.77" y="337.39" incLanes=":C4_10_0 C3C4_0 C3C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_4_0 :C4_4_1 :C4_6_0 :C4_12_0 :C4_12_1 :C4_14_0"/>
    <junction id=":C4_18_0" type="internal" x="195.84" y="345.53" incLanes=":C4_14_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_4_1 :C4_8_0 :C4_8_1 :C4_10_0"/>
    <junction id=":C5_15_0" type="internal" x="304.11" y="182.12" incLanes=":C5_3_0 D5C5_0 D5C5_1" intLanes=":C5_5_0 :C5_5_1 :C5_7_0 :C5_8_0 :C5_9_0 :C5_9_1 :C5_13_0 :C5_14_0"/>
    <junction id=":C5_16_0" type="internal" x="311.20" y="174.56" incLanes=":C5_7_0 C4C5_0 C4C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_9_0 :C5_9_1 :C5_11_0 :C5_12_0 :C5_13_0"/>
    <junction id=":C5_17_0" type="internal" x="298.69" y="169.17" incLanes=":C5_11_0 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_5_0 :C5_5_1 :C5_7_0 :C5_13_0 :C5_14_0"/>
    <junction id=":C5_18_0" type="internal" x="297.06" y="179.01" incLanes=":C5_14_0 C6C5_0 C6C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_4_0 :C5_5_0 :C5_5_1 :C5_9_0 :C5_9_1 :C5_11_0"/>
    <junction id=":C6_16_0" type="internal" x="504.43" y="183.58" incLanes=":C6_3_0 C5C6_0 C5C6_1" intLanes=":C6_5_0 :C6_5_1 :C6_7_0 :C6_8_0 :C6_9_0 :C6_9_1 :C6_13_0 :C6_13_1 :C6_15_0"/>
    <junction id=":C6_17_0" type="internal" x="502.84" y="170.05" incLanes=":C6_7_0 B6C6_0 B6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_9_0 :C6_9_1 :C6_11_0 :C6_12_0 :C6_13_0 :C6_13_1"/>
    <junction id=":C6_18_0" type="internal" x="493.51" y="173.57" incLanes=":C6_11_0 C1C6_0 C1C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_5_0 :C6_5_1 :C6_7_0 :C6_13_0 :C6_13_1 :C6_15_0"/>
    <junction id=":C6_19_0" type="internal" x="494.34" y="181.23" incLanes=":C6_15_0 D6C6_0 D6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_4_0 :C6_5_0 :C6_5_1 :C6_9_0 :C6_9_1 :C6_11_0"/>
    <junction id=":D1_15_0" type="internal" x="704.16" y="347.29" incLanes=":D1_3_0 C1D1_0 C1D1_1" intLanes=":D1_5_0 :D1_6_0 :D1_7_0 :D1_8_0 :D1_8_1 :D1_12_0 :D1_12_1 :D1_14_0"/>
    <junction id=":D1_16_0" type="internal" x="696.44" y="340.97" incLanes=":D1_6_0 D2D1_0 D2D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_8_0 :D1_8_1 :D1_10_0 :D1_11_0 :D1_12_0 :D1_12_1"/>
    <junction id=":D1_17_0" type="internal" x="690.23" y="345.52" incLanes=":D1_10_0 E1D1_0 E1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_6_0 :D1_12_0 :D1_12_1 :D1_14_0"/>
    <junction id=":D1_18_0" type="internal" x="693.23" y="355.43" incLanes=":D1_14_0 D6D1_0 D6D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_8_0 :D1_8_1 :D1_10_0"/>
    <junction id=":D2_15_0" type="internal" x="551.31" y="610.26" incLanes=":D2_3_0 C2D2_0 C2D2_1" intLanes=":D2_5_0 :D2_6_0 :D2_7_0 :D2_8_0 :D2_8_1 :D2_12_0 :D2_12_1 :D2_14_0"/>
    <junction id=":D2_16_0" type="internal" x="552.94" y="600.42" incLanes=":D2_6_0 D3D2_0 D3D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_8_0 :D2_8_1 :D2_10_0 :D2_11_0 :D2_12_0 :D2_12_1"/>
    <junction id=":D2_17_0" type="internal" x="545.89" y="597.31" incLanes=":D2_10_0 E2D2_0 E2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_6_0 :D2_12_0 :D2_12_1 :D2_14_0"/>
    <junction id=":D2_18_0" type="internal" x="538.80" y="604.87" incLanes=":D2_14_0 D1D2_0 D1D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_8_0 :D2_8_1 :D2_10_0"/>
    <junction id=":D3_15_0" type="internal" x="256.49" y="605.86" incLanes=":D3_2_0 D4D3_0 D4D3_1" intLanes=":D3_4_0 :D3_4_1 :D3_6_0 :D3_7_0 :D3_8_0 :D3_8_1 :D3_12_0 :D3_12_1 :D3_14_0"/>
    <junction id=":D3_16_0" type="internal" x="255.66" y="598.20" incLanes=":D3_6_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_8_0 :D3_8_1 :D3_10_0 :D3_11_0 :D3_12_0 :D3_12_1"/>
    <junction id=":D3_17_0" type="internal" x="245.57" y="595.85" incLanes=":D3_10_0 D2D3_0 D2D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_4_1 :D3_6_0 :D3_12_0 :D3_12_1 :D3_14_0"/>
    <junction id=":D3_18_0" type="internal" x="247.16" y="609.38" incLanes=":D3_14_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_4_1 :D3_8_0 :D3_8_1 :D3_10_0"/>
    <junction id=":D4_15_0" type="internal" x="103.56" y="351.85" incLanes=":D4_2_0 D5D4_0 D5D4_1" intLanes=":D4_4_0 :D4_4_1 :D4_6_0 :D4_7_0 :D4_8_0 :D4_8_1 :D4_12_0 :D4_12_1 :D4_14_0"/>
    <junction id=":D4_16_0" type="internal" x="109.77" y="347.30" incLanes=":D4_6_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_2_0 :D4_8_0 :D4_8_1 :D4_10_0 :D4_11_0 :D4_12_0 :D4_12_1"/>
    <junction id=":D4_17_0" type="internal" x="106.77" y="337.39" incLanes=":D4_10_0 D3D4_0 D3D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_4_0 :D4_4_1 :D4_6_0 :D4_12_0 :D4_12_1 :D4_14_0"/>
    <junction id=":D4_18_0" type="internal" x="95.84" y="345.53" incLanes=":D4_14_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_4_1 :D4_8_0 :D4_8_1 :D4_10_0"/>
    <junction id=":D5_15_0" type="internal" x="254.11" y="95.51" incLanes=":D5_3_0 E5D5_0 E5D5_1" intLanes=":D5_5_0 :D5_5_1 :D5_7_0 :D5_8_0 :D5_9_0 :D5_9_1 :D5_13_0 :D5_14_0"/>
    <junction id=":D5_16_0" type="internal" x="261.20" y="87.95" incLanes=":D5_7_0 D4D5_0 D4D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_9_0 :D5_9_1 :D5_11_0 :D5_12_0 :D5_13_0"/>
    <junction id=":D5_17_0" type="internal" x="248.69" y="82.56" incLanes=":D5_11_0 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_5_0 :D5_5_1 :D5_7_0 :D5_13_0 :D5_14_0"/>
    <junction id=":D5_18_0" type="internal" x="247.06" y="92.40" incLanes=":D5_14_0 D6D5_0 D6D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_4_0 :D5_5_0 :D5_5_1 :D5_9_0 :D5_9_1 :D5_11_0"/>
    <junction id=":D6_15_0" type="internal" x="554.43" y="96.97" incLanes=":D6_3_0 D5D6_0 D5D6_1" intLanes=":D6_5_0 :D6_5_1 :D6_7_0 :D6_8_0 :D6_9_0 :D6_12_0 :D6_12_1 :D6_14_0"/>
    <junction id=":D6_16_0" type="internal" x="552.84" y="83.44" incLanes=":D6_7_0 C6D6_0 C6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_9_0 :D6_10_0 :D6_11_0 :D6_12_0 :D6_12_1"/>
    <junction id=":D6_17_0" type="internal" x="543.51" y="86.96" incLanes=":D6_10_0 D1D6_0 D1D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_5_0 :D6_5_1 :D6_7_0 :D6_12_0 :D6_12_1 :D6_14_0"/>
    <junction id=":D6_18_0" type="internal" x="544.34" y="94.62" incLanes=":D6_14_0 E6D6_0 E6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_4_0 :D6_5_0 :D6_5_1 :D6_9_0 :D6_10_0"/>
    <junction id=":E1_9_0" type="internal" x="796.44" y="340.97" incLanes=":E1_2_0 E2E1_0 E2E1_1" intLanes=":E1_5_0 :E1_7_0 :E1_7_1"/>
    <junction id=":E2_9_0" type="internal" x="602.94" y="687.02" incLanes=":E2_2_0 E3E2_0 E3E2_1" intLanes=":E2_5_0 :E2_7_0 :E2_7_1"/>
    <junction id=":E3_8_0" type="internal" x="206.49" y="692.46" incLanes=":E3_2_0 E4E3_0 E4E3_1" intLanes=":E3_4_0 :E3_6_0 :E3_6_1"/>
    <junction id=":E4_9_0" type="internal" x="3.56" y="351.85" incLanes=":E4_2_0 E5E4_0 E5E4_1" intLanes=":E4_5_0 :E4_7_0 :E4_7_1"/>
    <junction id=":E5_9_0" type="internal" x="197.06" y="5.80" incLanes=":E5_8_0 E6E5_0 E6E5_1" intLanes=":E5_2_0 :E5_4_0 :E5_4_1"/>
    <junction id=":E6_8_0" type="internal" x="593.51" y="0.36" incLanes=":E6_5_0 E1E6_0 E1E6_1" intLanes=":E6_1_0 :E6_1_1 :E6_7_0"/>

    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="O"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_1" tl="B2" linkIndex="4" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B6" to="B6B5" fromLane="0" toLane="0" via=":B6_0_0" tl="B6" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B6" to="B6B5" fromLane="1" toLane="1" via=":B6_0_1" tl="B6" linkIndex="1" dir="r" state="o"/>
    <connection from="B1B6" to="B6C6" fromLane="1" toLane="1" via=":B6_2_0" tl="B6" linkIndex="2" dir="l" state="o"/>
    <connection from="B1C1" to="C1C6" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="r" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="s" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_1" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="l" state="o"/>
    <connection from="B2B1" to="B1B6" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_7_1" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="l" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_7_0" tl="C2" linkIndex="7" dir="r" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="s" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_8_1" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="l" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_6_1" tl="B2" linkIndex="7" dir="r" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_0_1" tl="B4" linkIndex="1" dir="r" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_2_0" tl="B4" linkIndex="2" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_4_1" tl="C3" linkIndex="5" dir="s" state="O"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_6_0" tl="C3" linkIndex="6" dir="l" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_3_1" tl="B3" linkIndex="4" dir="r" state="O"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="O"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_6_0" tl="B5" linkIndex="6" dir="r" state="O"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_7_0" tl="B5" linkIndex="7" dir="l" state="o"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_7_1" tl="B5" linkIndex="8" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="s" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_4_1" tl="C4" linkIndex="5" dir="s" state="O"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_6_0" tl="C4" linkIndex="6" dir="l" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="r" state="O"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_4_0" tl="B4" linkIndex="4" dir="l" state="o"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_4_1" tl="B4" linkIndex="5" dir="l" state="o"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_6_0" tl="B6" linkIndex="6" dir="r" state="O"/>
    <connection from="B5B6" to="B6C6" fromLane="1" toLane="1" via=":B6_6_1" tl="B6" linkIndex="7" dir="r" state="O"/>
    <connection from="B5B6" to="B6B1" fromLane="1" toLane="1" via=":B6_8_0" tl="B6" linkIndex="8" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_1_0" tl="C5" linkIndex="1" dir="s" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_1_1" tl="C5" linkIndex="2" dir="s" state="O"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_3_0" tl="C5" linkIndex="3" dir="l" state="o"/>
    <connection from="B6B1" to="B1C1" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="O"/>
    <connection from="B6B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_1" tl="B1" linkIndex="4" dir="r" state="O"/>
    <connection from="B6B1" to="B1B2" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="O"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_0_1" tl="B5" linkIndex="1" dir="r" state="O"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1" via=":B5_2_0" tl="B5" linkIndex="2" dir="l" state="O"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_12_0" tl="C6" linkIndex="12" dir="r" state="O"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_13_0" tl="C6" linkIndex="13" dir="s" state="O"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_13_1" tl="C6" linkIndex="14" dir="s" state="O"/>
    <connection from="B6C6" to="C6C1" fromLane="1" toLane="1" via=":C6_15_0" tl="C6" linkIndex="15" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_1" tl="B1" linkIndex="1" dir="r" state="O"/>
    <connection from="C1B1" to="B1B6" fromLane="1" toLane="1" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="O"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="L" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="l" state="o"/>
    <connection from="C1C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" tl="C6" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" tl="C6" linkIndex="1" dir="R" state="o"/>
    <connection from="C1C6" to="C6C5" fromLane="1" toLane="1" via=":C6_1_1" tl="C6" linkIndex="2" dir="R" state="o"/>
    <connection from="C1C6" to="C6D6" fromLane="1" toLane="1" via=":C6_3_0" tl="C6" linkIndex="3" dir="l" state="o"/>
    <connection from="C1D1" to="D1D6" fromLane="0" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="r" state="O"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="s" state="O"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_8_1" tl="D1" linkIndex="9" dir="s" state="O"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_10_0" tl="D1" linkIndex="10" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="l" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="l" state="O"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="r" state="o"/>
    <connection from="C2C1" to="C1C6" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="R" state="o"/>
    <connection from="C2C1" to="C1C6" fromLane="1" toLane="1" via=":C1_12_1" tl="C1" linkIndex="13" dir="R" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_14_0" tl="C1" linkIndex="14" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="L" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_7_0" tl="D2" linkIndex="7" dir="r" state="O"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="s" state="O"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_8_1" tl="D2" linkIndex="9" dir="s" state="O"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_10_0" tl="D2" linkIndex="10" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="O"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_6_1" tl="B3" linkIndex="7" dir="r" state="O"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="R" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="L" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="O"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_4_0" tl="D3" linkIndex="4" dir="s" state="O"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_4_1" tl="D3" linkIndex="5" dir="s" state="O"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_6_0" tl="D3" linkIndex="6" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="r" state="O"/>
    <connection from="C4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_6_1" tl="B4" linkIndex="7" dir="r" state="O"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_8_0" tl="B4" linkIndex="8" dir="l" state="O"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_7_0" tl="C3" linkIndex="7" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_8_0" tl="C3" linkIndex="8" dir="R" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_8_1" tl="C3" linkIndex="9" dir="R" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_10_0" tl="C3" linkIndex="10" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_12_0" tl="C5" linkIndex="12" dir="r" state="o"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_13_0" tl="C5" linkIndex="13" dir="L" state="o"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_14_0" tl="C5" linkIndex="14" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_3_0" tl="D4" linkIndex="3" dir="r" state="O"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_4_0" tl="D4" linkIndex="4" dir="s" state="O"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_4_1" tl="D4" linkIndex="5" dir="s" state="O"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_6_0" tl="D4" linkIndex="6" dir="l" state="o"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_3_0" tl="B5" linkIndex="3" dir="r" state="O"/>
    <connection from="C5B5" to="B5B6" fromLane="1" toLane="1" via=":B5_3_1" tl="B5" linkIndex="4" dir="r" state="O"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_5_0" tl="B5" linkIndex="5" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_7_0" tl="C4" linkIndex="7" dir="r" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_8_0" tl="C4" linkIndex="8" dir="R" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_8_1" tl="C4" linkIndex="9" dir="R" state="o"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_10_0" tl="C4" linkIndex="10" dir="l" state="o"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_8_0" tl="C6" linkIndex="8" dir="r" state="o"/>
    <connection from="C5C6" to="C6C1" fromLane="0" toLane="0" via=":C6_9_0" tl="C6" linkIndex="9" dir="L" state="o"/>
    <connection from="C5C6" to="C6C1" fromLane="1" toLane="1" via=":C6_9_1" tl="C6" linkIndex="10" dir="L" state="o"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1" via=":C6_11_0" tl="C6" linkIndex="11" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="O"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_1_0" tl="D5" linkIndex="1" dir="s" state="O"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_1_1" tl="D5" linkIndex="2" dir="s" state="O"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_3_0" tl="D5" linkIndex="3" dir="l" state="o"/>
    <connection from="C6B6" to="B6B1" fromLane="0" toLane="0" via=":B6_3_0" tl="B6" linkIndex="3" dir="r" state="O"/>
    <connection from="C6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_4_0" tl="B6" linkIndex="4" dir="l" state="O"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1" via=":B6_4_1" tl="B6" linkIndex="5" dir="l" state="O"/>
    <connection from="C6C1" to="C1D1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="C6C1" to="C1C2" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="L" state="o"/>
    <connection from="C6C1" to="C1B1" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="l" state="o"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_4_0" tl="C5" linkIndex="4" dir="r" state="o"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_5_0" tl="C5" linkIndex="5" dir="R" state="o"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_5_1" tl="C5" linkIndex="6" dir="R" state="o"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1" via=":C5_7_0" tl="C5" linkIndex="7" dir="l" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_11_0" tl="D6" linkIndex="11" dir="r" state="O"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_12_0" tl="D6" linkIndex="12" dir="s" state="O"/>
    <connection from="C6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_12_1" tl="D6" linkIndex="13" dir="s" state="O"/>
    <connection from="C6D6" to="D6D1" fromLane="1" toLane="1" via=":D6_14_0" tl="D6" linkIndex="14" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="D1C1" to="C1C6" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="L" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_6_0" tl="D2" linkIndex="6" dir="l" state="o"/>
    <connection from="D1D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" tl="D6" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D6" to="D6D5" fromLane="0" toLane="0" via=":D6_1_0" tl="D6" linkIndex="1" dir="R" state="o"/>
    <connection from="D1D6" to="D6D5" fromLane="1" toLane="1" via=":D6_1_1" tl="D6" linkIndex="2" dir="R" state="o"/>
    <connection from="D1D6" to="D6E6" fromLane="1" toLane="1" via=":D6_3_0" tl="D6" linkIndex="3" dir="l" state="o"/>
    <connection from="D1E1" to="E1E6" fromLane="0" toLane="0" via=":E1_3_0" tl="E1" linkIndex="3" dir="r" state="o"/>
    <connection from="D1E1" to="E1E6" fromLane="1" toLane="1" via=":E1_3_1" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_5_0" tl="E1" linkIndex="5" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="r" state="o"/>
    <connection from="D2D1" to="D1D6" fromLane="0" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="R" state="o"/>
    <connection from="D2D1" to="D1D6" fromLane="1" toLane="1" via=":D1_12_1" tl="D1" linkIndex="13" dir="R" state="o"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_14_0" tl="D1" linkIndex="14" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_1_0" tl="D3" linkIndex="1" dir="L" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_3_0" tl="E2" linkIndex="3" dir="r" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_3_1" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_5_0" tl="E2" linkIndex="5" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="r" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="s" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_12_1" tl="C3" linkIndex="13" dir="s" state="O"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_14_0" tl="C3" linkIndex="14" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_11_0" tl="D2" linkIndex="11" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" tl="D2" linkIndex="12" dir="R" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_12_1" tl="D2" linkIndex="13" dir="R" state="o"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_14_0" tl="D2" linkIndex="14" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="o"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_1_0" tl="D4" linkIndex="1" dir="L" state="o"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_2_0" tl="D4" linkIndex="2" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_3_0" tl="E3" linkIndex="3" dir="r" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_4_0" tl="E3" linkIndex="4" dir="l" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="r" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_12_0" tl="C4" linkIndex="12" dir="s" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_12_1" tl="C4" linkIndex="13" dir="s" state="O"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_14_0" tl="C4" linkIndex="14" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_7_0" tl="D3" linkIndex="7" dir="r" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_8_0" tl="D3" linkIndex="8" dir="R" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_8_1" tl="D3" linkIndex="9" dir="R" state="o"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_10_0" tl="D3" linkIndex="10" dir="l" state="o"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_12_0" tl="D5" linkIndex="12" dir="r" state="o"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_13_0" tl="D5" linkIndex="13" dir="L" state="o"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_14_0" tl="D5" linkIndex="14" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_3_0" tl="E4" linkIndex="3" dir="r" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_3_1" tl="E4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4E4" to="E4E5" fromLane="1" toLane="1" via=":E4_5_0" tl="E4" linkIndex="5" dir="l" state="o"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_8_0" tl="C5" linkIndex="8" dir="r" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_9_0" tl="C5" linkIndex="9" dir="s" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_9_1" tl="C5" linkIndex="10" dir="s" state="O"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_11_0" tl="C5" linkIndex="11" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_7_0" tl="D4" linkIndex="7" dir="r" state="o"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_8_0" tl="D4" linkIndex="8" dir="R" state="o"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_8_1" tl="D4" linkIndex="9" dir="R" state="o"/>
    <connection from="D5D4" to="D4E4" fromLane="1" toLane="1" via=":D4_10_0" tl="D4" linkIndex="10" dir="l" state="o"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_8_0" tl="D6" linkIndex="8" dir="r" state="o"/>
    <connection from="D5D6" to="D6D1" fromLane="1" toLane="1" via=":D6_9_0" tl="D6" linkIndex="9" dir="L" state="o"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1" via=":D6_10_0" tl="D6" linkIndex="10" dir="l" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_0_0" tl="E5" linkIndex="0" dir="r" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="1" toLane="1" via=":E5_0_1" tl="E5" linkIndex="1" dir="r" state="o"/>
    <connection from="D5E5" to="E5E6" fromLane="1" toLane="1" via=":E5_2_0" tl="E5" linkIndex="2" dir="l" state="o"/>
    <connection from="D6C6" to="C6C1" fromLane="0" toLane="0" via=":C6_4_0" tl="C6" linkIndex="4" dir="r" state="O"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_5_0" tl="C6" linkIndex="5" dir="s" state="O"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_5_1" tl="C6" linkIndex="6" dir="s" state="O"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_7_0" tl="C6" linkIndex="7" dir="l" state="o"/>
    <connection from="D6D1" to="D1E1" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="D6D1" to="D1D2" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="L" state="o"/>
    <connection from="D6D1" to="D1C1" fromLane="1" toLane="1" via=":D1_6_0" tl="D1" linkIndex="6" dir="l" state="o"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_4_0" tl="D5" linkIndex="4" dir="r" state="o"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_5_0" tl="D5" linkIndex="5" dir="R" state="o"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_5_1" tl="D5" linkIndex="6" dir="R" state="o"/>
    <connection from="D6D5" to="D5E5" fromLane="1" toLane="1" via=":D5_7_0" tl="D5" linkIndex="7" dir="l" state="o"/>
    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_6_0" tl="E6" linkIndex="6" dir="r" state="o"/>
    <connection from="D6E6" to="E6E1" fromLane="1" toLane="1" via=":E6_7_0" tl="E6" linkIndex="7" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="E1D1" to="D1D6" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="L" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_0_1" tl="E2" linkIndex="1" dir="L" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_2_0" tl="E2" linkIndex="2" dir="l" state="o"/>
    <connection from="E1E6" to="E6D6" fromLane="0" toLane="0" via=":E6_0_0" tl="E6" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E6" to="E6E5" fromLane="0" toLane="0" via=":E6_1_0" tl="E6" linkIndex="1" dir="R" state="O"/>
    <connection from="E1E6" to="E6E5" fromLane="1" toLane="1" via=":E6_1_1" tl="E6" linkIndex="2" dir="R" state="O"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_6_0" tl="E1" linkIndex="6" dir="r" state="O"/>
    <connection from="E2E1" to="E1E6" fromLane="0" toLane="0" via=":E1_7_0" tl="E1" linkIndex="7" dir="R" state="O"/>
    <connection from="E2E1" to="E1E6" fromLane="1" toLane="1" via=":E1_7_1" tl="E1" linkIndex="8" dir="R" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="L" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_0_1" tl="E3" linkIndex="1" dir="L" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_2_0" tl="E3" linkIndex="2" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_11_0" tl="D3" linkIndex="11" dir="r" state="O"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_12_0" tl="D3" linkIndex="12" dir="s" state="O"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_12_1" tl="D3" linkIndex="13" dir="s" state="O"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_14_0" tl="D3" linkIndex="14" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_6_0" tl="E2" linkIndex="6" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_7_0" tl="E2" linkIndex="7" dir="R" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_7_1" tl="E2" linkIndex="8" dir="R" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="L" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_0_1" tl="E4" linkIndex="1" dir="L" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_2_0" tl="E4" linkIndex="2" dir="l" state="o"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_11_0" tl="D4" linkIndex="11" dir="r" state="O"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_12_0" tl="D4" linkIndex="12" dir="s" state="O"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_12_1" tl="D4" linkIndex="13" dir="s" state="O"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_14_0" tl="D4" linkIndex="14" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_5_0" tl="E3" linkIndex="5" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_6_0" tl="E3" linkIndex="6" dir="R" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_6_1" tl="E3" linkIndex="7" dir="R" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_6_0" tl="E5" linkIndex="6" dir="L" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1" via=":E5_6_1" tl="E5" linkIndex="7" dir="L" state="O"/>
    <connection from="E4E5" to="E5D5" fromLane="1" toLane="1" via=":E5_8_0" tl="E5" linkIndex="8" dir="l" state="o"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_8_0" tl="D5" linkIndex="8" dir="r" state="O"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_9_0" tl="D5" linkIndex="9" dir="s" state="O"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_9_1" tl="D5" linkIndex="10" dir="s" state="O"/>
    <connection from="E5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_11_0" tl="D5" linkIndex="11" dir="l" state="o"/>
    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0" via=":E4_6_0" tl="E4" linkIndex="6" dir="r" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_7_0" tl="E4" linkIndex="7" dir="R" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_7_1" tl="E4" linkIndex="8" dir="R" state="O"/>
    <connection from="E5E6" to="E6E1" fromLane="0" toLane="0" via=":E6_3_0" tl="E6" linkIndex="3" dir="L" state="O"/>
    <connection from="E5E6" to="E6E1" fromLane="1" toLane="1" via=":E6_3_1" tl="E6" linkIndex="4" dir="L" state="O"/>
    <connection from="E5E6" to="E6D6" fromLane="1" toLane="1" via=":E6_5_0" tl="E6" linkIndex="5" dir="l" state="o"/>
    <connection from="E6D6" to="D6D1" fromLane="0" toLane="0" via=":D6_4_0" tl="D6" linkIndex="4" dir="r" state="O"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_5_0" tl="D6" linkIndex="5" dir="s" state="O"/>
    <connection from="E6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_5_1" tl="D6" linkIndex="6" dir="s" state="O"/>
    <connection from="E6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_7_0" tl="D6" linkIndex="7" dir="l" state="o"/>
    <connection from="E6E1" to="E1E2" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="L" state="O"/>
    <connection from="E6E1" to="E1E2" fromLane="1" toLane="1" via=":E1_0_1" tl="E1" linkIndex="1" dir="L" state="O"/>
    <connection from="E6E1" to="E1D1" fromLane="1" toLane="1" via=":E1_2_0" tl="E1" linkIndex="2" dir="l" state="o"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0" via=":E5_3_0" tl="E5" linkIndex="3" dir="r" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_4_0" tl="E5" linkIndex="4" dir="R" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="1" toLane="1" via=":E5_4_1" tl="E5" linkIndex="5" dir="R" state="O"/>

    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_2" to="B1B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="1" via=":B1_9_0" dir="l" state="m"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_6" to="B1B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="1" via=":B2_9_0" dir="l" state="m"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_6" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3B4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="0" toLane="1" via=":B3_9_0" dir="l" state="m"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B4_2" to="B4B5" fromLane="0" toLane="1" via=":B4_9_0" dir="l" state="m"/>
    <connection from=":B4_9" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B4_6" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4B5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B4_8" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_0" to="B5B4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B5_2" to="B5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="1" via=":B5_9_0" dir="l" state="m"/>
    <connection from=":B5_9" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_7" to="B5B6" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B6_0" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_0" to="B6B5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B6_2" to="B6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_3" to="B6B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_4" to="B6B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_4" to="B6B5" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B6_6" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_6" to="B6C6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B6_8" to="B6B1" fromLane="0" toLane="1" via=":B6_9_0" dir="l" state="m"/>
    <connection from=":B6_9" to="B6B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C6" fromLane="0" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_7" to="C1C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_10" to="C1C2" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_12" to="C1C6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_12" to="C1C6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C1_14" to="C1D1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="1" via=":C2_14_0" dir="l" state="m"/>
    <connection from=":C2_14" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="1" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_6" to="C3C4" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_7" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_12" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_12" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_14" to="C3C2" fromLane="0" toLane="1" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="1" via=":C4_15_0" dir="l" state="m"/>
    <connection from=":C4_15" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_6" to="C4C5" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_7" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_11" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_12" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_12" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_14" to="C4C3" fromLane="0" toLane="1" via=":C4_18_0" dir="l" state="m"/>
    <connection from=":C4_18" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_0" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_1" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_3" to="C5C6" fromLane="0" toLane="1" via=":C5_15_0" dir="l" state="m"/>
    <connection from=":C5_15" to="C5C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C5_7" to="C5D5" fromLane="0" toLane="1" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_8" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_11" to="C5C4" fromLane="0" toLane="1" via=":C5_17_0" dir="l" state="m"/>
    <connection from=":C5_17" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_12" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_13" to="C5C6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C5_14" to="C5B5" fromLane="0" toLane="1" via=":C5_18_0" dir="l" state="m"/>
    <connection from=":C5_18" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":C6_3" to="C6D6" fromLane="0" toLane="1" via=":C6_16_0" dir="l" state="m"/>
    <connection from=":C6_16" to="C6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_7" to="C6C5" fromLane="0" toLane="1" via=":C6_17_0" dir="l" state="m"/>
    <connection from=":C6_17" to="C6C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_8" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_9" to="C6C1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C6_9" to="C6C1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":C6_11" to="C6B6" fromLane="0" toLane="1" via=":C6_18_0" dir="l" state="m"/>
    <connection from=":C6_18" to="C6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_12" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_13" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_13" to="C6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_15" to="C6C1" fromLane="0" toLane="1" via=":C6_19_0" dir="l" state="m"/>
    <connection from=":C6_19" to="C6C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D6" fromLane="0" toLane="1" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_7" to="D1D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_10" to="D1D2" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_12" to="D1D6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D1_12" to="D1D6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D1_14" to="D1E1" fromLane="0" toLane="1" via=":D1_18_0" dir="l" state="m"/>
    <connection from=":D1_18" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="1" via=":D2_15_0" dir="l" state="m"/>
    <connection from=":D2_15" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_10" to="D2D3" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D2_14" to="D2E2" fromLane="0" toLane="1" via=":D2_18_0" dir="l" state="m"/>
    <connection from=":D2_18" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D3_2" to="D3C3" fromLane="0" toLane="1" via=":D3_15_0" dir="l" state="m"/>
    <connection from=":D3_15" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_4" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_4" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_6" to="D3D4" fromLane="0" toLane="1" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_7" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_8" to="D3D2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D3_8" to="D3D2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D3_10" to="D3E3" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_12" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_12" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_14" to="D3D2" fromLane="0" toLane="1" via=":D3_18_0" dir="l" state="m"/>
    <connection from=":D3_18" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_0" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D4_2" to="D4C4" fromLane="0" toLane="1" via=":D4_15_0" dir="l" state="m"/>
    <connection from=":D4_15" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_3" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_4" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_6" to="D4D5" fromLane="0" toLane="1" via=":D4_16_0" dir="l" state="m"/>
    <connection from=":D4_16" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_7" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_8" to="D4D3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D4_8" to="D4D3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D4_10" to="D4E4" fromLane="0" toLane="1" via=":D4_17_0" dir="l" state="m"/>
    <connection from=":D4_17" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_11" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_12" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_12" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_14" to="D4D3" fromLane="0" toLane="1" via=":D4_18_0" dir="l" state="m"/>
    <connection from=":D4_18" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_0" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_1" to="D5E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_3" to="D5D6" fromLane="0" toLane="1" via=":D5_15_0" dir="l" state="m"/>
    <connection from=":D5_15" to="D5D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_4" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_5" to="D5D4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_5" to="D5D4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D5_7" to="D5E5" fromLane="0" toLane="1" via=":D5_16_0" dir="l" state="m"/>
    <connection from=":D5_16" to="D5E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_8" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_9" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_9" to="D5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_11" to="D5D4" fromLane="0" toLane="1" via=":D5_17_0" dir="l" state="m"/>
    <connection from=":D5_17" to="D5D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_12" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_13" to="D5D6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D5_14" to="D5C5" fromLane="0" toLane="1" via=":D5_18_0" dir="l" state="m"/>
    <connection from=":D5_18" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="1" via=":D6_15_0" dir="l" state="m"/>
    <connection from=":D6_15" to="D6E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_4" to="D6D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_7" to="D6D5" fromLane="0" toLane="1" via=":D6_16_0" dir="l" state="m"/>
    <connection from=":D6_16" to="D6D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_8" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_9" to="D6D1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D6_10" to="D6C6" fromLane="0" toLane="1" via=":D6_17_0" dir="l" state="m"/>
    <connection from=":D6_17" to="D6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_11" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_12" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_12" to="D6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_14" to="D6D1" fromLane="0" toLane="1" via=":D6_18_0" dir="l" state="m"/>
    <connection from=":D6_18" to="D6D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1E2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E1_0" to="E1E2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E1_2" to="E1D1" fromLane="0" toLane="1" via=":E1_9_0" dir="l" state="m"/>
    <connection from=":E1_9" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_3" to="E1E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_3" to="E1E6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E1_5" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_6" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_7" to="E1E6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E1_7" to="E1E6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E2_0" to="E2E3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E2_0" to="E2E3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E2_2" to="E2D2" fromLane="0" toLane="1" via=":E2_9_0" dir="l" state="m"/>
    <connection from=":E2_9" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_3" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_3" to="E2E1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E2_5" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_6" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E3_0" to="E3E4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E3_0" to="E3E4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E3_2" to="E3D3" fromLane="0" toLane="1" via=":E3_8_0" dir="l" state="m"/>
    <connection from=":E3_8" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_3" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_6" to="E3E2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E3_6" to="E3E2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E4_0" to="E4E5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E4_0" to="E4E5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E4_2" to="E4D4" fromLane="0" toLane="1" via=":E4_9_0" dir="l" state="m"/>
    <connection from=":E4_9" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_3" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_3" to="E4E3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E4_5" to="E4E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_6" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E5_0" to="E5E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_0" to="E5E4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E5_2" to="E5E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_3" to="E5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_4" to="E5E4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E5_4" to="E5E4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E5_6" to="E5E6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E5_6" to="E5E6" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E5_8" to="E5D5" fromLane="0" toLane="1" via=":E5_9_0" dir="l" state="m"/>
    <connection from=":E5_9" to="E5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_0" to="E6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E6_3" to="E6E1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E6_3" to="E6E1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":E6_5" to="E6D6" fromLane="0" toLane="1" via=":E6_8_0" dir="l" state="m"/>
    <connection from=":E6_8" to="E6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_6" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_7" to="E6E1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
